//! Where a YAML node, a mapping entry or a list item ends in the text, found from the place
//! the parser reported, so that recovery can set it aside or write a placeholder over it.
//!
//! This is a reading of YAML's layout rules (YAML 1.2, chapters 6-8: block collections end
//! where the indentation falls back; flow collections at their matching bracket; a plain
//! scalar at `: `, ` #`, the line's end, or in flow context at `,[]{}`), enough for the
//! files wingrange reads. It never needs to be exact: an edit built on a wrong extent is
//! refused by the re-reading that checks it (`super::recover`).

/// A place in a text: 0-based line and character index in that line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub struct Place {
    pub line: usize,
    pub column: usize,
}

/// A stretch of text from `start` to `end` (exclusive).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Span {
    pub start: Place,
    pub end: Place,
}

/// A text split into lines of characters (the split on `\n` keeps every line, so joining
/// them back gives the text).
pub struct Lines {
    pub rows: Vec<Vec<char>>,
}

/// Characters that end a plain scalar in a flow collection.
const FLOW_INDICATORS: &str = ",[]{}";

impl Lines {
    pub fn new(text: &str) -> Self {
        Lines {
            rows: text.split('\n').map(|l| l.chars().collect()).collect(),
        }
    }

    /// The character at `p`, if the line reaches it.
    fn at(&self, p: Place) -> Option<char> {
        self.rows.get(p.line)?.get(p.column).copied()
    }

    /// The end of line `line`.
    fn line_end(&self, line: usize) -> Place {
        let column = self.rows.get(line).map_or(0, Vec::len);
        Place { line, column }
    }

    /// The indentation of `line`, or `None` for a blank or comment-only line.
    fn indent(&self, line: usize) -> Option<usize> {
        let row = self.rows.get(line)?;
        let k = row.iter().position(|c| *c != ' ')?;
        (row[k] != '#' && row[k] != '\r').then_some(k)
    }

    /// The first place at or after `p` on its line that is not a space.
    fn skip_spaces(&self, mut p: Place) -> Place {
        while self.at(p) == Some(' ') {
            p.column += 1;
        }
        p
    }

    /// The innermost flow collection `p` is inside: the place of its open bracket, found
    /// among the brackets before `p` outside quoted scalars and comments; `None` in block
    /// context.
    pub fn flow_opener(&self, p: Place) -> Option<Place> {
        let mut open: Vec<Place> = Vec::new();
        let mut cursor = Place { line: 0, column: 0 };
        while cursor < p {
            let Some(c) = self.at(cursor) else {
                cursor = Place {
                    line: cursor.line + 1,
                    column: 0,
                };
                continue;
            };
            let before = cursor
                .column
                .checked_sub(1)
                .and_then(|k| self.rows[cursor.line].get(k));
            match c {
                '[' | '{' => open.push(cursor),
                ']' | '}' => {
                    open.pop();
                }
                '\'' | '"' if before.is_none_or(|b| " [{,:".contains(*b)) => {
                    cursor = self.quoted_end(cursor);
                    continue;
                }
                '#' if before.is_none_or(|b| *b == ' ') => {
                    cursor = self.line_end(cursor.line);
                    continue;
                }
                _ => {}
            }
            cursor.column += 1;
        }
        open.pop()
    }

    /// Whether `p` is in flow context.
    fn in_flow(&self, p: Place) -> bool {
        self.flow_opener(p).is_some()
    }

    /// Whether the entry `entry` shares its mapping with another entry (setting aside the
    /// only entry of a map would leave an empty value, whose error is the edit's doing).
    pub fn has_sibling(&self, entry: Span) -> bool {
        match self.flow_opener(entry.start) {
            Some(opener) => {
                let end = self.flow_end(opener);
                let mut cursor = Place {
                    column: opener.column + 1,
                    ..opener
                };
                while cursor < end {
                    let outside = cursor < entry.start || cursor >= entry.end;
                    match self.at(cursor) {
                        None => {
                            cursor = Place {
                                line: cursor.line + 1,
                                column: 0,
                            }
                        }
                        Some(c) => {
                            if outside && !" ,}]#".contains(c) {
                                return true;
                            }
                            cursor.column += 1;
                        }
                    }
                }
                false
            }
            None => self.block_sibling(entry),
        }
    }

    /// [`Lines::has_sibling`] in block context: a line below the entry, or above it, whose
    /// key sits at the entry's key's column, with no line of the parent between.
    fn block_sibling(&self, entry: Span) -> bool {
        let column = entry.start.column;
        let key_column = |line: usize| -> Option<(usize, usize)> {
            let indent = self.indent(line)?;
            let row = &self.rows[line];
            let mut k = indent;
            while starts_item(&row[k..]) {
                k = (k + 1..row.len())
                    .find(|&j| row[j] != ' ')
                    .unwrap_or(row.len());
            }
            Some((indent, k))
        };
        let below = (entry.end.line + 1..self.rows.len()).find_map(key_column);
        if below.is_some_and(|(indent, k)| indent == column && k == column) {
            return true;
        }
        let first_on_line = self.rows[entry.start.line][..column]
            .iter()
            .all(|c| *c == ' ');
        if !first_on_line {
            return false;
        }
        for line in (0..entry.start.line).rev() {
            let Some((indent, k)) = key_column(line) else {
                continue;
            };
            if k == column {
                return true;
            }
            if indent < column {
                return false;
            }
        }
        false
    }

    /// The place just after the quoted scalar opening at `p` (`''` is a quote inside a
    /// single-quoted scalar, `\` escapes inside a double-quoted one); it may span lines.
    fn quoted_end(&self, p: Place) -> Place {
        let quote = self.at(p).unwrap_or('"');
        let mut cursor = Place {
            column: p.column + 1,
            ..p
        };
        while cursor.line < self.rows.len() {
            match self.at(cursor) {
                None => {
                    cursor = Place {
                        line: cursor.line + 1,
                        column: 0,
                    }
                }
                Some('\\') if quote == '"' => cursor.column += 2,
                Some(c) if c == quote => {
                    let next = Place {
                        column: cursor.column + 1,
                        ..cursor
                    };
                    if quote == '\'' && self.at(next) == Some('\'') {
                        cursor.column += 2;
                    } else {
                        return next;
                    }
                }
                Some(_) => cursor.column += 1,
            }
        }
        self.line_end(self.rows.len().saturating_sub(1))
    }

    /// The place just after the flow collection opening at `p`, at its matching bracket.
    fn flow_end(&self, p: Place) -> Place {
        let mut depth = 0usize;
        let mut cursor = p;
        while cursor.line < self.rows.len() {
            let before = cursor
                .column
                .checked_sub(1)
                .and_then(|k| self.rows[cursor.line].get(k));
            match self.at(cursor) {
                None => {
                    cursor = Place {
                        line: cursor.line + 1,
                        column: 0,
                    };
                    continue;
                }
                Some('[' | '{') => depth += 1,
                Some(']' | '}') => {
                    depth = depth.saturating_sub(1);
                    if depth == 0 {
                        return Place {
                            column: cursor.column + 1,
                            ..cursor
                        };
                    }
                }
                Some('\'' | '"') if before.is_none_or(|b| " [{,:".contains(*b)) => {
                    cursor = self.quoted_end(cursor);
                    continue;
                }
                Some('#') if before.is_none_or(|b| *b == ' ') => {
                    cursor = Place {
                        line: cursor.line + 1,
                        column: 0,
                    };
                    continue;
                }
                Some(_) => {}
            }
            cursor.column += 1;
        }
        self.line_end(self.rows.len().saturating_sub(1))
    }

    /// The place just after the scalar starting at `p`: a quoted scalar to its closing quote,
    /// a plain one to `: `, ` #`, the line's end or (in flow context) a flow indicator,
    /// without trailing spaces.
    fn scalar_end(&self, p: Place, flow: bool) -> Place {
        if matches!(self.at(p), Some('\'' | '"')) {
            return self.quoted_end(p);
        }
        let row = &self.rows[p.line.min(self.rows.len() - 1)];
        let mut k = p.column;
        while let Some(&c) = row.get(k) {
            let next = row.get(k + 1).copied();
            let ends_key =
                c == ':' && next.is_none_or(|n| n == ' ' || (flow && FLOW_INDICATORS.contains(n)));
            let comment = c == '#' && k > 0 && row[k - 1] == ' ';
            if ends_key || comment || (flow && FLOW_INDICATORS.contains(c)) {
                break;
            }
            k += 1;
        }
        while k > p.column && row[k - 1] == ' ' {
            k -= 1;
        }
        Place { column: k, ..p }
    }

    /// The scalar starting at `p`, as far as [`Lines::scalar_end`] reads it in its context.
    pub fn scalar_span(&self, p: Place) -> Span {
        Span {
            start: p,
            end: self.scalar_end(p, self.in_flow(p)),
        }
    }

    /// The place of the `:` after the key starting at `key`, if it is a key.
    fn colon_after(&self, key: Place, flow: bool) -> Option<Place> {
        let colon = self.skip_spaces(self.scalar_end(key, flow));
        let next = self.at(Place {
            column: colon.column + 1,
            ..colon
        });
        let ends_key = next.is_none_or(|n| n == ' ' || (flow && FLOW_INDICATORS.contains(n)));
        (self.at(colon) == Some(':') && ends_key && colon.line == key.line).then_some(colon)
    }

    /// Whether the scalar at `p` is a mapping key.
    pub fn is_key(&self, p: Place) -> bool {
        self.colon_after(p, self.in_flow(p)).is_some()
    }

    /// The end of the block that follows `line`: the later lines indented more than
    /// `indent` (or as much, when `same` allows a line there), with the blank lines between
    /// them.
    fn block_end(&self, line: usize, indent: usize, same: impl Fn(&[char]) -> bool) -> Place {
        let mut end = self.line_end(line);
        for next in line + 1..self.rows.len() {
            match self.indent(next) {
                None => continue,
                Some(k) if k > indent || (k == indent && same(&self.rows[next][k..])) => {
                    end = self.line_end(next);
                }
                Some(_) => break,
            }
        }
        end
    }

    /// The value node starting at `p`: a flow collection, a quoted or plain scalar, a block
    /// sequence (a `- ` item and its siblings) or a block mapping (a key and its siblings).
    pub fn node(&self, p: Place) -> Span {
        let flow = self.in_flow(p);
        let c = self.at(p);
        let dash = c == Some('-')
            && matches!(
                self.at(Place {
                    column: p.column + 1,
                    ..p
                }),
                None | Some(' ')
            );
        let end = match c {
            Some('[' | '{') => self.flow_end(p),
            Some('|' | '>') if !flow => {
                self.block_end(p.line, self.indent(p.line).unwrap_or(0), |_| false)
            }
            _ if dash && !flow => self.block_end(p.line, p.column, starts_item),
            _ if !flow && self.colon_after(p, false).is_some() => {
                self.block_end(p.line, p.column.saturating_sub(1), |_| true)
            }
            _ => self.scalar_end(p, flow),
        };
        Span { start: p, end }
    }

    /// Where the value of the entry whose key starts at `key` begins: on the key's line after
    /// the `:`, else on the first more-indented line below; `None` for an empty value.
    pub fn value_of(&self, key: Place) -> Option<Place> {
        let flow = self.in_flow(key);
        let colon = self.colon_after(key, flow)?;
        let here = self.skip_spaces(Place {
            column: colon.column + 1,
            ..colon
        });
        match self.at(here) {
            Some('#') | None if !flow => {
                let next = (key.line + 1..self.rows.len()).find(|&l| self.indent(l).is_some())?;
                let k = self.indent(next)?;
                let deeper =
                    k > key.column || (k == key.column && starts_item(&self.rows[next][k..]));
                deeper.then_some(Place {
                    line: next,
                    column: k,
                })
            }
            Some(',' | '}' | ']') | None => None,
            Some(_) => Some(here),
        }
    }

    /// The mapping entry whose key starts at `key`: the key, its value and, in a flow
    /// mapping, the `,` after it.
    pub fn entry(&self, key: Place) -> Option<Span> {
        let flow = self.in_flow(key);
        let colon = self.colon_after(key, flow)?;
        let value_end = self.value_of(key).map_or(
            Place {
                column: colon.column + 1,
                ..colon
            },
            |v| self.node(v).end,
        );
        let end = if flow {
            let after = self.skip_spaces(value_end);
            match self.at(after) {
                Some(',') => Place {
                    column: after.column + 1,
                    ..after
                },
                _ => value_end,
            }
        } else {
            value_end.max(self.block_end(key.line, key.column, starts_item))
        };
        Some(Span { start: key, end })
    }

    /// The key named `name` whose value starts at `value`: before it on its line, or ending
    /// the nearest line above with something in it.
    pub fn key_of(&self, value: Place, name: &str) -> Option<Place> {
        let row = self.rows.get(value.line)?;
        let before = row.get(..value.column)?;
        let (line, text) = if before.iter().all(|c| *c == ' ') {
            let line = (0..value.line).rev().find(|&l| self.indent(l).is_some())?;
            (line, self.rows[line].as_slice())
        } else {
            (value.line, before)
        };
        let comment = text
            .windows(2)
            .position(|w| w == [' ', '#'])
            .unwrap_or(text.len());
        let mut head = &text[..comment];
        while let Some((' ', rest)) = head.split_last() {
            head = rest;
        }
        let mut head = head.strip_suffix(&[':'])?;
        while let Some((' ', rest)) = head.split_last() {
            head = rest;
        }
        let (start, key) = match head.split_last() {
            Some((&q, inner)) if q == '\'' || q == '"' => {
                let open = inner.iter().rposition(|c| *c == q)?;
                (open, &inner[open + 1..])
            }
            _ => {
                let start = head
                    .iter()
                    .rposition(|c| " {,".contains(*c))
                    .map_or(0, |k| k + 1);
                (start, &head[start..])
            }
        };
        (key.iter().collect::<String>() == name).then_some(Place {
            line,
            column: start,
        })
    }

    /// The list item whose node starts at `p`: from its `- ` (on `p`'s line, or alone on
    /// the line above) to the item's end; in a flow list, the node and the `,` after it.
    pub fn list_item(&self, p: Place) -> Option<Span> {
        if let Some(opener) = self.flow_opener(p) {
            let end = self.node(p).end;
            let after = self.skip_spaces(end);
            let end = match self.at(after) {
                Some(',') => Place {
                    column: after.column + 1,
                    ..after
                },
                _ => end,
            };
            return (self.at(opener) == Some('[')).then_some(Span { start: p, end });
        }
        let row = self.rows.get(p.line)?;
        let before: String = row.get(..p.column)?.iter().collect();
        let dash = match before.trim_end().strip_suffix('-') {
            Some(lead) => Place {
                line: p.line,
                column: lead.chars().count(),
            },
            None if before.trim().is_empty() => {
                let line = (0..p.line).rev().find(|&l| self.indent(l).is_some())?;
                let k = self.indent(line)?;
                (self.rows[line][k..].iter().collect::<String>().trim_end() == "-")
                    .then_some(Place { line, column: k })?
            }
            None => return None,
        };
        Some(Span {
            start: dash,
            end: self.block_end(dash.line, dash.column, |_| false),
        })
    }
}

/// Whether a line's content (from its indentation on) starts a block sequence item.
fn starts_item(rest: &[char]) -> bool {
    rest.first() == Some(&'-') && rest.get(1).is_none_or(|c| *c == ' ')
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(line: usize, column: usize) -> Place {
        Place { line, column }
    }

    #[test]
    fn a_block_entry_takes_its_more_indented_lines() {
        let lines = Lines::new("a: 1\nsolver:\n  - rtol: 1\n  - x\nb: 2\n");
        let entry = lines.entry(at(1, 0));
        assert_eq!(
            entry,
            Some(Span {
                start: at(1, 0),
                end: at(3, 5)
            })
        );
        assert_eq!(lines.value_of(at(1, 0)), Some(at(2, 2)));
        assert_eq!(lines.key_of(at(2, 2), "solver"), Some(at(1, 0)));
    }

    #[test]
    fn a_flow_entry_takes_its_comma() {
        let lines = Lines::new("p: { name: a, guidanc: [x, y], until: b }");
        let key = at(0, 14);
        assert!(lines.is_key(key));
        assert_eq!(
            lines.entry(key),
            Some(Span {
                start: key,
                end: at(0, 30)
            })
        );
        assert_eq!(lines.key_of(at(0, 23), "guidanc"), Some(key));
        assert_eq!(lines.key_of(at(0, 23), "until"), None);
    }

    #[test]
    fn a_list_item_runs_from_its_dash() {
        let lines = Lines::new("l:\n  - name: a\n    x: 1\n  - name: b\n");
        assert_eq!(
            lines.list_item(at(1, 4)),
            Some(Span {
                start: at(1, 2),
                end: at(2, 8)
            })
        );
        let flow = Lines::new("l: [ {a: 1}, {b: 2} ]");
        assert_eq!(
            flow.list_item(at(0, 5)),
            Some(Span {
                start: at(0, 5),
                end: at(0, 12)
            })
        );
    }

    #[test]
    fn an_entry_alone_in_its_map_has_no_sibling() {
        let lines = Lines::new(
            "u: [ {altitude: 3}, {a: 1, b: 2} ]\nl:\n  - bogus: 1\n  - name: x\n    c: 2",
        );
        let alone = lines.entry(at(0, 6)).unwrap_or(Span {
            start: at(0, 0),
            end: at(0, 0),
        });
        assert!(!lines.has_sibling(alone));
        let shared = lines.entry(at(0, 21)).unwrap_or(alone);
        assert!(lines.has_sibling(shared));
        let item = lines.entry(at(2, 4)).unwrap_or(alone);
        assert!(!lines.has_sibling(item));
        let below = lines.entry(at(3, 4)).unwrap_or(alone);
        assert!(lines.has_sibling(below));
        let above = lines.entry(at(4, 4)).unwrap_or(alone);
        assert!(lines.has_sibling(above));
    }

    #[test]
    fn brackets_in_quotes_and_comments_do_not_count() {
        let lines = Lines::new("a: '[' # {\nb: \"}\" \nc: [1, 2]");
        assert_eq!(lines.flow_opener(at(2, 0)), None);
        assert_eq!(lines.flow_opener(at(2, 4)), Some(at(2, 3)));
        assert_eq!(lines.node(at(2, 3)).end, at(2, 9));
    }
}
