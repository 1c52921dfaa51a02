//! A study's progress bar (indicatif): members done, rate and time left, drawn only when
//! standard output is a terminal, so that piped or redirected output holds the results alone.
//! It is drawn on standard error: the console lines hold standard output's lock while the
//! members run on other threads, which tick the bar.

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

/// The bar of one study run; hidden when not drawn.
pub struct Progress(ProgressBar);

impl Progress {
    /// A bar over `members`, drawn (on standard error) when `terminal` is true (the caller
    /// passes `std::io::stdout().is_terminal()`), else hidden.
    pub fn new(name: &str, members: usize, terminal: bool) -> Self {
        if !terminal {
            return Progress(ProgressBar::hidden());
        }
        let bar = ProgressBar::with_draw_target(Some(members as u64), ProgressDrawTarget::stderr());
        let style = ProgressStyle::with_template(
            "{msg} [{bar:30}] {pos}/{len} members, {per_sec}, ETA {eta}",
        )
        .map(|s| s.progress_chars("=> "))
        .unwrap_or_else(|_| ProgressStyle::default_bar());
        bar.set_style(style);
        bar.set_message(format!("study {}", crate::text::escape_controls(name)));
        Progress(bar)
    }

    /// One member done.
    pub fn tick(&self) {
        self.0.inc(1);
    }

    /// Remove the bar (the study's closing line follows).
    pub fn finish(&self) {
        self.0.finish_and_clear();
    }

    pub fn is_hidden(&self) -> bool {
        self.0.is_hidden()
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn nothing_is_drawn_when_stdout_is_not_a_terminal() {
        let p = super::Progress::new("s", 10, false);
        assert!(p.is_hidden());
        p.tick();
        p.finish();
    }
}
