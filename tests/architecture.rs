//! Architecture invariants (ARCHITECTURE.md), checked over the source's `use` lines and paths.
//!
//! - The modules form layers; a module uses only modules of its own layer or of the layers
//!   before it, and nothing is a cycle. The back edges that remain are listed, each with why,
//!   and the list can only shrink: an entry that no longer occurs fails the test.
//! - Only the scenario's raw layer (`src/scenario/raw/`) derives `Deserialize`; any other
//!   place that still does is listed the same way.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// Layers, first to last.
const LAYERS: &[&[&str]] = &[
    &["units", "numeric", "text", "files"],
    &[
        "atmosphere",
        "earth",
        "geometry",
        "propulsion",
        "aero",
        "stability",
    ],
    &["scenario"],
    &["guidance"],
    &["sim"],
    &["audit", "validate", "inspect"],
    &["suite"],
    &["report"],
    &["study"],
    &["main"],
];

/// Back edges still present: (from, to, why).
const KNOWN_BACK_EDGES: &[(&str, &str, &str)] = &[];

/// Files outside `scenario/raw.rs` that still derive `Deserialize`.
const KNOWN_DESERIALIZE: &[&str] = &[];

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let entries = std::fs::read_dir(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
    for entry in entries.flatten() {
        let path = entry.path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The top-level module a file belongs to: `src/sim/run.rs` -> `sim`, `src/units.rs` -> `units`.
fn module_of(file: &Path) -> String {
    let rel = file.strip_prefix("src").unwrap_or(file);
    let first = rel
        .components()
        .next()
        .map(|c| c.as_os_str().to_string_lossy().into_owned());
    first
        .unwrap_or_default()
        .trim_end_matches(".rs")
        .to_string()
}

/// The code of a file without its comments (line comments and doc comments).
fn code(text: &str) -> String {
    text.lines()
        .map(|line| match line.find("//") {
            Some(i) => &line[..i],
            None => line,
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// The modules `code` names as `crate::<module>`.
fn crate_paths(code: &str) -> BTreeSet<String> {
    code.match_indices("crate::")
        .map(|(i, m)| {
            code[i + m.len()..]
                .chars()
                .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                .collect::<String>()
        })
        .filter(|m| !m.is_empty())
        .collect()
}

fn layer_of(module: &str) -> Option<usize> {
    LAYERS.iter().position(|layer| layer.contains(&module))
}

fn sources() -> Vec<(PathBuf, String)> {
    let mut files = Vec::new();
    rust_files(Path::new("src"), &mut files);
    files.sort();
    files
        .into_iter()
        .map(|f| {
            let text = std::fs::read_to_string(&f).unwrap_or_else(|e| panic!("{e}"));
            (f, code(&text))
        })
        .collect()
}

fn dependency_graph() -> BTreeMap<String, BTreeSet<String>> {
    let mut graph: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for (file, code) in sources() {
        let from = module_of(&file);
        let uses = graph.entry(from.clone()).or_default();
        uses.extend(crate_paths(&code).into_iter().filter(|to| *to != from));
    }
    graph
}

#[test]
fn every_module_is_in_a_layer_and_uses_only_the_layers_before_it() {
    let graph = dependency_graph();
    let mut problems = Vec::new();
    let mut back_edges = BTreeSet::new();
    for (from, uses) in &graph {
        if from == "lib" {
            continue;
        }
        let Some(own) = layer_of(from) else {
            problems.push(format!("module '{from}' is in no layer of this test"));
            continue;
        };
        for to in uses {
            match layer_of(to) {
                None => problems.push(format!("'{from}' uses '{to}', which is in no layer")),
                Some(layer) if layer > own => {
                    back_edges.insert((from.clone(), to.clone()));
                }
                Some(_) => {}
            }
        }
    }
    for (from, to) in &back_edges {
        if !KNOWN_BACK_EDGES
            .iter()
            .any(|(f, t, _)| f == from && t == to)
        {
            problems.push(format!("'{from}' uses '{to}', a later layer"));
        }
    }
    for (from, to, _) in KNOWN_BACK_EDGES {
        if !back_edges.contains(&(from.to_string(), to.to_string())) {
            problems.push(format!(
                "'{from}' no longer uses '{to}': remove it from KNOWN_BACK_EDGES"
            ));
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn the_module_graph_has_no_cycle_but_the_known_back_edges() {
    let mut graph = dependency_graph();
    for (from, to, _) in KNOWN_BACK_EDGES {
        if let Some(uses) = graph.get_mut(*from) {
            uses.remove(*to);
        }
    }
    // Kahn's algorithm: what cannot be ordered is on a cycle.
    let mut remaining = graph.clone();
    loop {
        let free: Vec<String> = remaining
            .iter()
            .filter(|(_, uses)| uses.iter().all(|u| !remaining.contains_key(u)))
            .map(|(m, _)| m.clone())
            .collect();
        if free.is_empty() {
            break;
        }
        for m in free {
            remaining.remove(&m);
        }
    }
    assert!(remaining.is_empty(), "modules on a cycle: {remaining:?}");
}

#[test]
fn only_the_raw_layer_derives_deserialize() {
    let mut found = BTreeSet::new();
    for (file, code) in sources() {
        let name = file.to_string_lossy().replace('\\', "/");
        let derives = code
            .lines()
            .any(|l| l.contains("#[derive(") && l.contains("Deserialize"));
        if !name.starts_with("src/scenario/raw/") && derives {
            found.insert(name);
        }
    }
    let known: BTreeSet<String> = KNOWN_DESERIALIZE.iter().map(|s| s.to_string()).collect();
    let new: Vec<&String> = found.difference(&known).collect();
    let gone: Vec<&String> = known.difference(&found).collect();
    assert!(
        new.is_empty(),
        "derive Deserialize outside scenario/raw/: {new:?}"
    );
    assert!(
        gone.is_empty(),
        "no longer derive Deserialize (remove from the list): {gone:?}"
    );
}
