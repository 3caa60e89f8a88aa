//! The module graph of every crate of the workspace has no cycles (beyond
//! any listed in [`KNOWN_CYCLES`], empty since issue 21; the list may only
//! shrink). A module refers to another by `crate::other` in
//! its code, in a `use` line or a full path; test code (`#[cfg(test)]`
//! items and `*tests.rs` files) is left out, since a test may look at its
//! module from any side.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// The cycles of today's code, each as the crate and its modules in
/// alphabetical order: none since issue 21 broke the last four. A cycle
/// that is broken must be taken off this list (the test says so); a new
/// one fails the test.
const KNOWN_CYCLES: &[(&str, &[&str])] = &[];

/// `text` without comments, string and character literals (their insides
/// become spaces, so that a `crate::x` in a message is not a reference).
fn code_only(text: &str) -> String {
    let b = text.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        match b[i] {
            b'/' if b.get(i + 1) == Some(&b'/') => {
                while i < b.len() && b[i] != b'\n' {
                    i += 1;
                }
            }
            b'/' if b.get(i + 1) == Some(&b'*') => {
                let mut depth = 0;
                while i < b.len() {
                    if b[i] == b'/' && b.get(i + 1) == Some(&b'*') {
                        depth += 1;
                        i += 2;
                    } else if b[i] == b'*' && b.get(i + 1) == Some(&b'/') {
                        depth -= 1;
                        i += 2;
                        if depth == 0 {
                            break;
                        }
                    } else {
                        i += 1;
                    }
                }
            }
            b'r' if matches!(b.get(i + 1), Some(b'"' | b'#')) && (i == 0 || !b[i - 1].is_ascii_alphanumeric()) => {
                // A raw string: r"…", r#"…"#.
                let mut j = i + 1;
                let mut hashes = 0;
                while b.get(j) == Some(&b'#') {
                    hashes += 1;
                    j += 1;
                }
                if b.get(j) != Some(&b'"') {
                    out.push(b[i]);
                    i += 1;
                    continue;
                }
                j += 1;
                loop {
                    if j >= b.len() {
                        break;
                    }
                    if b[j] == b'"' && b[j + 1..].iter().take(hashes).filter(|&&c| c == b'#').count() == hashes {
                        j += 1 + hashes;
                        break;
                    }
                    j += 1;
                }
                out.push(b' ');
                i = j;
            }
            b'"' => {
                i += 1;
                while i < b.len() && b[i] != b'"' {
                    if b[i] == b'\\' {
                        i += 1;
                    }
                    i += 1;
                }
                i += 1;
                out.push(b' ');
            }
            b'\'' => {
                // A character literal ('x', '\n', '\u{..}'), not a lifetime.
                let end = if b.get(i + 1) == Some(&b'\\') {
                    b[i + 2..].iter().position(|&c| c == b'\'').map(|p| i + 2 + p)
                } else if b.get(i + 2) == Some(&b'\'') {
                    Some(i + 2)
                } else {
                    None
                };
                match end {
                    Some(e) => {
                        out.push(b' ');
                        i = e + 1;
                    }
                    None => {
                        out.push(b[i]);
                        i += 1;
                    }
                }
            }
            c => {
                out.push(c);
                i += 1;
            }
        }
    }
    String::from_utf8_lossy(&out).into_owned()
}

/// `code` without the items under `#[cfg(test)]` (the attribute, then the
/// item up to its closing brace or semicolon).
fn without_tests(code: &str) -> String {
    let mut out = String::with_capacity(code.len());
    let mut rest = code;
    while let Some(at) = rest.find("#[cfg(test)]") {
        out.push_str(&rest[..at]);
        let after = &rest[at..];
        let b = after.as_bytes();
        let mut depth = 0usize;
        let mut end = after.len();
        for (k, &c) in b.iter().enumerate() {
            match c {
                b'{' => depth += 1,
                b'}' => {
                    depth = depth.saturating_sub(1);
                    if depth == 0 {
                        end = k + 1;
                        break;
                    }
                }
                b';' if depth == 0 => {
                    end = k + 1;
                    break;
                }
                _ => {}
            }
        }
        rest = &after[end..];
    }
    out.push_str(rest);
    out
}

/// The top-level modules that `code` names after `crate::`, directly or in
/// a `crate::{a, b::c}` group.
fn references(code: &str, modules: &BTreeSet<String>) -> BTreeSet<String> {
    let mut found = BTreeSet::new();
    let ident = |s: &str| s.chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect::<String>();
    let mut rest = code;
    while let Some(at) = rest.find("crate::") {
        let before = rest[..at].chars().next_back();
        rest = &rest[at + "crate::".len()..];
        if before.is_some_and(|c| c.is_alphanumeric() || c == '_' || c == '$') {
            continue; // `offcrane_crate::`, `$crate::`
        }
        let tail = rest.trim_start();
        if let Some(group) = tail.strip_prefix('{') {
            // The group's first-level names.
            let mut depth = 0usize;
            let mut name_start = true;
            for (k, c) in group.char_indices() {
                match c {
                    '{' => depth += 1,
                    '}' if depth == 0 => break,
                    '}' => depth -= 1,
                    ',' if depth == 0 => name_start = true,
                    c if name_start && (c.is_alphanumeric() || c == '_') => {
                        let name = ident(&group[k..]);
                        if modules.contains(&name) {
                            found.insert(name);
                        }
                        name_start = false;
                    }
                    _ => {}
                }
            }
        } else {
            let name = ident(tail);
            if modules.contains(&name) {
                found.insert(name);
            }
        }
    }
    found
}

/// The `.rs` files under `dir`, recursively.
fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let mut entries: Vec<PathBuf> = std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().path()).collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// A crate's module graph: each top-level module and the top-level
/// modules its code refers to.
fn module_graph(src: &Path) -> BTreeMap<String, BTreeSet<String>> {
    let mut modules = BTreeSet::new();
    for e in std::fs::read_dir(src).unwrap() {
        let p = e.unwrap().path();
        let stem = p.file_stem().unwrap().to_string_lossy().into_owned();
        if p.is_dir() || (p.extension().is_some_and(|x| x == "rs") && stem != "lib" && stem != "main") {
            modules.insert(stem);
        }
    }
    let mut graph: BTreeMap<String, BTreeSet<String>> = modules.iter().map(|m| (m.clone(), BTreeSet::new())).collect();
    let mut files = Vec::new();
    rust_files(src, &mut files);
    for f in files {
        let rel = f.strip_prefix(src).unwrap();
        let top = rel.components().next().unwrap().as_os_str().to_string_lossy();
        let module = top.trim_end_matches(".rs").to_string();
        let name = f.file_name().unwrap().to_string_lossy();
        if !modules.contains(&module) || name.ends_with("tests.rs") {
            continue;
        }
        let code = without_tests(&code_only(&std::fs::read_to_string(&f).unwrap()));
        let refs = references(&code, &modules);
        graph.get_mut(&module).unwrap().extend(refs.into_iter().filter(|r| *r != module));
    }
    graph
}

/// The strongly connected components of more than one module (Tarjan's
/// algorithm), each sorted.
fn cycles(graph: &BTreeMap<String, BTreeSet<String>>) -> Vec<Vec<String>> {
    struct State<'a> {
        graph: &'a BTreeMap<String, BTreeSet<String>>,
        index: BTreeMap<&'a str, usize>,
        low: BTreeMap<&'a str, usize>,
        stack: Vec<&'a str>,
        on_stack: BTreeSet<&'a str>,
        out: Vec<Vec<String>>,
    }
    fn visit<'a>(s: &mut State<'a>, v: &'a str) {
        let n = s.index.len();
        s.index.insert(v, n);
        s.low.insert(v, n);
        s.stack.push(v);
        s.on_stack.insert(v);
        for w in &s.graph[v] {
            let w = w.as_str();
            if !s.index.contains_key(w) {
                visit(s, w);
                let lw = s.low[w];
                let lv = s.low.get_mut(v).unwrap();
                *lv = (*lv).min(lw);
            } else if s.on_stack.contains(w) {
                let iw = s.index[w];
                let lv = s.low.get_mut(v).unwrap();
                *lv = (*lv).min(iw);
            }
        }
        if s.low[v] == s.index[v] {
            let mut component = Vec::new();
            while let Some(w) = s.stack.pop() {
                s.on_stack.remove(w);
                component.push(w.to_string());
                if w == v {
                    break;
                }
            }
            if component.len() > 1 {
                component.sort();
                s.out.push(component);
            }
        }
    }
    let mut s = State {
        graph,
        index: BTreeMap::new(),
        low: BTreeMap::new(),
        stack: Vec::new(),
        on_stack: BTreeSet::new(),
        out: Vec::new(),
    };
    for v in graph.keys() {
        if !s.index.contains_key(v.as_str()) {
            visit(&mut s, v);
        }
    }
    s.out.sort();
    s.out
}

#[test]
fn the_module_graphs_have_no_cycles_but_the_known_ones() {
    let crates = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut found = BTreeSet::new();
    let mut names: Vec<String> = std::fs::read_dir(&crates)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| crates.join(n).join("src").is_dir())
        .collect();
    names.sort();
    assert!(names.len() >= 4, "{names:?}");
    for name in &names {
        for c in cycles(&module_graph(&crates.join(name).join("src"))) {
            found.insert((name.clone(), c));
        }
    }
    let known: BTreeSet<(String, Vec<String>)> =
        KNOWN_CYCLES.iter().map(|(k, ms)| (k.to_string(), ms.iter().map(|m| m.to_string()).collect())).collect();
    let new: Vec<_> = found.difference(&known).collect();
    let gone: Vec<_> = known.difference(&found).collect();
    assert!(new.is_empty(), "new module cycles (crate, modules that refer to each other): {new:?}");
    assert!(gone.is_empty(), "cycles broken since: take them off KNOWN_CYCLES in this file: {gone:?}");
}

#[test]
fn references_are_found_in_code_and_not_in_comments_strings_or_tests() {
    let modules: BTreeSet<String> = ["a", "b", "c", "d"].iter().map(|s| s.to_string()).collect();
    let code = r#"
        use crate::a::X; // crate::b in a comment
        use crate::{c::Y, Z};
        let s = "crate::d in a string";
        #[cfg(test)]
        mod tests { use crate::d::W; }
    "#;
    let refs = references(&without_tests(&code_only(code)), &modules);
    assert_eq!(refs, ["a", "c"].iter().map(|s| s.to_string()).collect());
    let mut g = BTreeMap::new();
    g.insert("a".to_string(), ["b".to_string()].into());
    g.insert("b".to_string(), ["a".to_string()].into());
    g.insert("c".to_string(), ["a".to_string()].into());
    assert_eq!(cycles(&g), vec![vec!["a".to_string(), "b".to_string()]]);
}

/// The repository's root folder.
fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The names of the files in `dir` ending in one of `ends`, sorted.
fn files_ending(dir: &Path, ends: &[&str]) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| ends.iter().any(|e| n.ends_with(e)))
        .collect();
    names.sort();
    names
}

/// The pages that list the shipped scenario files name every one of them,
/// so that a new example cannot be left out of their counts and lists.
#[test]
fn the_docs_name_every_shipped_scenario_file() {
    let examples = files_ending(&root().join("examples"), &[".toml", ".csv"]);
    assert!(examples.len() >= 10, "{examples:?}");
    for page in ["docs/scenario.md", "docs/reference-crane.md"] {
        let text = std::fs::read_to_string(root().join(page)).unwrap();
        let missing: Vec<_> = examples.iter().filter(|f| !text.contains(f.as_str())).collect();
        assert!(missing.is_empty(), "{page} does not name {missing:?}");
    }
}

/// The README, the front page, links every page of `docs/`.
#[test]
fn the_readme_links_every_page_of_the_docs() {
    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    let pages = files_ending(&root().join("docs"), &[".md"]);
    assert!(pages.len() >= 10, "{pages:?}");
    let missing: Vec<_> = pages.iter().filter(|p| !readme.contains(&format!("](docs/{p})"))).collect();
    assert!(missing.is_empty(), "README.md does not link {missing:?}");
}

/// `docs/api.md` lists every column of `timeseries.csv` with the unit and
/// the description of the library's table (`results::COLUMNS`), in order.
#[test]
fn the_docs_table_of_the_time_series_columns_is_the_librarys() {
    let doc = std::fs::read_to_string(root().join("docs/api.md")).unwrap();
    let head = "| column | unit | what it holds |\n|---|---|---|\n";
    let start = doc.find(head).expect("docs/api.md has the table of the time series columns") + head.len();
    let rows: String = doc[start..].lines().take_while(|l| l.starts_with('|')).map(|l| format!("{l}\n")).collect();
    let expected: String = offcrane::COLUMNS.iter().map(|c| c.quantity().markdown_row()).collect();
    assert!(rows == expected, "docs/api.md's table of the time series columns should read:\n{head}{expected}");
}
