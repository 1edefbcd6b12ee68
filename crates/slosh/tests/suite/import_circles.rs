//! The library's imports run one way: no two modules of `crates/slosh/src` import each other, directly or through a
//! longer circle. Read from the source text (`use crate::…`, `use super::…` and inline `crate::…`/`super::…` paths),
//! with each path resolved through the `pub use` re-exports to the module that defines the item. A module and its
//! own ancestors are not a circle (a parent declares its children and re-exports them; children use its error
//! type). Code under `#[cfg(test)]` is left out: a test may reach wherever it checks.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

type Module = Vec<String>;

/// Every `.rs` file under `src`, by module path (`mission/check.rs` is `["mission", "check"]`, `lib.rs` is `[]`).
fn modules(src: &Path) -> BTreeMap<Module, PathBuf> {
    fn walk(dir: &Path, src: &Path, out: &mut BTreeMap<Module, PathBuf>) {
        for entry in std::fs::read_dir(dir).expect("the source directory is readable") {
            let path = entry.expect("a directory entry").path();
            if path.is_dir() {
                walk(&path, src, out);
            } else if path.extension().is_some_and(|e| e == "rs") {
                let relative = path.strip_prefix(src).unwrap().with_extension("");
                let mut module: Module = relative
                    .components()
                    .map(|c| c.as_os_str().to_string_lossy().into_owned())
                    .collect();
                if matches!(module.last().map(String::as_str), Some("mod" | "lib")) {
                    module.pop();
                }
                out.insert(module, path);
            }
        }
    }
    let mut out = BTreeMap::new();
    walk(src, src, &mut out);
    out
}

/// The code of a file without comments, string and character literals, and `#[cfg(test)]` items.
fn code(text: &str) -> String {
    let chars: Vec<char> = text.chars().collect();
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    while i < chars.len() {
        let at = |i: usize, n: usize| chars.get(i + n).copied().unwrap_or('\0');
        match chars[i] {
            '/' if at(i, 1) == '/' => {
                while i < chars.len() && chars[i] != '\n' {
                    i += 1;
                }
            }
            '/' if at(i, 1) == '*' => {
                i += 2;
                while i < chars.len() && !(chars[i] == '*' && at(i, 1) == '/') {
                    i += 1;
                }
                i += 2;
            }
            'r' if (at(i, 1) == '#' || at(i, 1) == '"') && !prev_is_ident(&chars, i) => {
                let hashes = (1..).take_while(|&n| at(i, n) == '#').count();
                if at(i, 1 + hashes) != '"' {
                    out.push('r');
                    i += 1;
                    continue;
                }
                i += 2 + hashes;
                let close: String = std::iter::once('"')
                    .chain("#".repeat(hashes).chars())
                    .collect();
                while i < chars.len() && !chars[i..].iter().collect::<String>().starts_with(&close)
                {
                    i += 1;
                }
                i += close.len();
                out.push_str("\"\"");
            }
            '"' => {
                i += 1;
                while i < chars.len() && chars[i] != '"' {
                    i += if chars[i] == '\\' { 2 } else { 1 };
                }
                i += 1;
                out.push_str("\"\"");
            }
            // A character literal ('{', '\n'); a lifetime ('a) has no closing quote right after.
            '\'' if at(i, 1) == '\\' || at(i, 2) == '\'' => {
                i += if at(i, 1) == '\\' { 2 } else { 1 };
                while i < chars.len() && chars[i] != '\'' {
                    i += 1;
                }
                i += 1;
                out.push_str("' '");
            }
            c => {
                out.push(c);
                i += 1;
            }
        }
    }
    without_test_items(&out)
}

fn prev_is_ident(chars: &[char], i: usize) -> bool {
    i > 0 && (chars[i - 1].is_alphanumeric() || chars[i - 1] == '_')
}

/// Drops each `#[cfg(test)]` item: up to its `;` if that comes before any `{`, else its balanced `{…}` block.
fn without_test_items(code: &str) -> String {
    let mut out = String::new();
    let mut rest = code;
    while let Some(at) = rest.find("#[cfg(test)]") {
        out.push_str(&rest[..at]);
        let item = &rest[at..];
        let semicolon = item.find(';');
        let Some(open) = item.find('{').filter(|&o| semicolon.is_none_or(|s| o < s)) else {
            rest = &item[semicolon.map_or(item.len(), |s| s + 1)..];
            continue;
        };
        let mut depth = 0usize;
        let mut end = item.len();
        for (k, c) in item[open..].char_indices() {
            match c {
                '{' => depth += 1,
                '}' => {
                    depth -= 1;
                    if depth == 0 {
                        end = open + k + 1;
                        break;
                    }
                }
                _ => {}
            }
        }
        rest = &item[end..];
    }
    out.push_str(rest);
    out
}

/// `a::{b, c::{d, e}}` as `a::b`, `a::c::d`, `a::c::e` (an `as` rename dropped).
fn expand(tree: &str) -> Vec<String> {
    let tree: String = tree.split_whitespace().collect::<Vec<_>>().join(" ");
    let Some(open) = tree.find('{') else {
        let path = tree.split(" as ").next().unwrap_or("");
        return vec![path.replace(' ', "")];
    };
    let (prefix, body) = (
        &tree[..open],
        &tree[open + 1..tree.rfind('}').unwrap_or(tree.len())],
    );
    let mut parts = Vec::new();
    let (mut depth, mut start) = (0, 0);
    for (k, c) in body.char_indices() {
        match c {
            '{' => depth += 1,
            '}' => depth -= 1,
            ',' if depth == 0 => {
                parts.push(&body[start..k]);
                start = k + 1;
            }
            _ => {}
        }
    }
    parts.push(&body[start..]);
    parts
        .into_iter()
        .filter(|p| !p.trim().is_empty())
        .flat_map(|p| {
            expand(p)
                .into_iter()
                .map(move |e| format!("{}{e}", prefix.trim()))
        })
        .collect()
}

/// One path a file names, absolute from the crate root, and whether it is a `pub use` (a re-export).
struct Named {
    path: Vec<String>,
    reexport: bool,
}

fn named(module: &Module, code: &str, modules: &BTreeMap<Module, PathBuf>) -> Vec<Named> {
    let mut raw: Vec<(String, bool)> = Vec::new();
    let mut rest = code;
    while let Some(at) = find_word(rest, "use") {
        let before = rest[..at].trim_end();
        // `pub use` or `pub(crate) use`: the last `pub(` before the `use`, with nothing after its `)`.
        let reexport = before.ends_with("pub")
            || before
                .rsplit_once("pub(")
                .is_some_and(|(_, rest)| rest.ends_with(')') && !rest.contains([';', '{', '}']));
        let end = rest[at..].find(';').map_or(rest.len(), |e| at + e);
        raw.extend(
            expand(&rest[at + 3..end])
                .into_iter()
                .map(|p| (p, reexport)),
        );
        rest = &rest[end.min(rest.len())..];
        if !rest.is_empty() {
            rest = &rest[1..];
        }
    }
    // Inline paths (`crate::damping::apply(…)`), which import as surely as a `use`.
    for start in ["crate::", "super::"] {
        let mut from = 0;
        while let Some(k) = code[from..].find(start) {
            let k = from + k;
            from = k + start.len();
            let before = code[..k].chars().next_back().unwrap_or(' ');
            if before.is_alphanumeric() || before == '_' || before == ':' {
                continue;
            }
            let end = code[k..]
                .find(|c: char| !(c.is_alphanumeric() || c == '_' || c == ':'))
                .map_or(code.len(), |e| k + e);
            raw.push((code[k..end].trim_end_matches(':').to_string(), false));
        }
    }
    raw.into_iter()
        .filter_map(|(path, reexport)| {
            let mut segments: Vec<String> = path.split("::").map(str::to_string).collect();
            let mut base: Vec<String> = match segments.first().map(String::as_str) {
                Some("crate") => {
                    segments.remove(0);
                    Vec::new()
                }
                Some("super" | "self") => {
                    let mut base = module.clone();
                    while let Some(first) = segments.first().map(String::as_str) {
                        match first {
                            "super" => drop(base.pop()),
                            "self" => {}
                            _ => break,
                        }
                        segments.remove(0);
                    }
                    base
                }
                // A path from a child module (`pub use config::Mission;` in a mod.rs); others are other crates.
                Some(first) => {
                    let mut child = module.clone();
                    child.push(first.to_string());
                    if !modules.contains_key(&child) {
                        return None;
                    }
                    module.clone()
                }
                None => return None,
            };
            base.extend(segments);
            Some(Named {
                path: base,
                reexport,
            })
        })
        .collect()
}

/// The position of `word` as a whole word in `text`.
fn find_word(text: &str, word: &str) -> Option<usize> {
    let mut from = 0;
    while let Some(k) = text[from..].find(word) {
        let k = from + k;
        let before = text[..k].chars().next_back().unwrap_or(' ');
        let after = text[k + word.len()..].chars().next().unwrap_or(' ');
        if !(before.is_alphanumeric() || before == '_') && after.is_whitespace() {
            return Some(k);
        }
        from = k + word.len();
    }
    None
}

/// The module that defines what `path` names: its longest module prefix, followed through that module's re-export
/// of the next name, if it has one.
fn resolve(
    path: &[String],
    modules: &BTreeMap<Module, PathBuf>,
    reexports: &BTreeMap<(Module, String), Vec<String>>,
    depth: usize,
) -> Module {
    let length = (0..=path.len())
        .rev()
        .find(|&n| modules.contains_key(&path[..n]))
        .unwrap_or(0);
    let module = path[..length].to_vec();
    if let Some(next) = path.get(length)
        && depth < 16
        && let Some(target) = reexports.get(&(module.clone(), next.clone()))
        && target.as_slice() != path
    {
        let mut followed = target.clone();
        followed.extend(path[length + 1..].iter().cloned());
        return resolve(&followed, modules, reexports, depth + 1);
    }
    module
}

/// Every import between two modules neither of which contains the other: (from, to) -> the first path that makes it.
fn imports(src: &Path) -> BTreeMap<(Module, Module), String> {
    let modules = modules(src);
    let named: BTreeMap<Module, Vec<Named>> = modules
        .iter()
        .map(|(module, path)| {
            let text = std::fs::read_to_string(path).expect("a source file is readable");
            (module.clone(), named(module, &code(&text), &modules))
        })
        .collect();
    let mut reexports = BTreeMap::new();
    for (module, names) in &named {
        for name in names.iter().filter(|n| n.reexport) {
            if let Some(last) = name.path.last().filter(|l| *l != "*") {
                reexports.insert((module.clone(), last.clone()), name.path.clone());
            }
        }
    }
    let mut edges = BTreeMap::new();
    for (from, names) in &named {
        for name in names {
            let to = resolve(&name.path, &modules, &reexports, 0);
            if !from.starts_with(&to) && !to.starts_with(from) {
                edges
                    .entry((from.clone(), to))
                    .or_insert_with(|| name.path.join("::"));
            }
        }
    }
    edges
}

/// The circles: each set of more than one module in which every module reaches every other.
fn circles(edges: &BTreeMap<(Module, Module), String>) -> Vec<BTreeSet<Module>> {
    let nodes: BTreeSet<&Module> = edges.keys().flat_map(|(a, b)| [a, b]).collect();
    let reach = |from: &Module| -> BTreeSet<Module> {
        let mut seen = BTreeSet::new();
        let mut stack = vec![from.clone()];
        while let Some(node) = stack.pop() {
            for ((a, b), _) in edges.range((node.clone(), Vec::new())..) {
                if *a != node {
                    break;
                }
                if seen.insert(b.clone()) {
                    stack.push(b.clone());
                }
            }
        }
        seen
    };
    // Small graph (a hundred modules): the circle of a module is every module it reaches that reaches it back.
    let reached: BTreeMap<&Module, BTreeSet<Module>> =
        nodes.iter().map(|n| (*n, reach(n))).collect();
    let mut found: Vec<BTreeSet<Module>> = Vec::new();
    for node in &nodes {
        if found.iter().any(|c| c.contains(*node)) {
            continue;
        }
        let circle: BTreeSet<Module> = reached[node]
            .iter()
            .filter(|other| reached[other].contains(*node))
            .cloned()
            .chain(std::iter::once((*node).clone()))
            .collect();
        if circle.len() > 1 {
            found.push(circle);
        }
    }
    found
}

fn src() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("src")
}

fn module(path: &str) -> Module {
    path.split('/').map(str::to_string).collect()
}

#[test]
fn no_two_library_modules_import_each_other() {
    let edges = imports(&src());
    let circles = circles(&edges);
    let described: Vec<String> = circles
        .iter()
        .map(|circle| {
            let inside: Vec<String> = edges
                .iter()
                .filter(|((a, b), _)| circle.contains(a) && circle.contains(b))
                .map(|((a, b), why)| format!("{} -> {} ({why})", a.join("/"), b.join("/")))
                .collect();
            inside.join("; ")
        })
        .collect();
    assert!(
        described.is_empty(),
        "import circles in crates/slosh/src (move the shared piece to a lower module both use):\n{}",
        described.join("\n")
    );
}

/// The finder finds what it must: the imports the layers are made of, through a re-export, and a circle when one is
/// made (the two this test was written for, check <-> config and burn <-> fly, as they were).
#[test]
fn the_circle_finder_sees_imports_reexports_and_circles() {
    let edges = imports(&src());
    // A plain `use super::config::…` and an inline `crate::damping::apply(…)`.
    assert!(edges.contains_key(&(module("mission/burn"), module("mission/config"))));
    assert!(edges.contains_key(&(module("mission/burn"), module("damping"))));
    // `crate::numeric::AxisymmetricTank` is defined in numeric/geometry and re-exported by numeric.
    assert!(edges.contains_key(&(module("mission/config"), module("numeric/geometry"))));
    // The parent-child pair is not an import between rooms.
    assert!(!edges.contains_key(&(module("mission/check"), module("mission"))));

    let mut with_circle = edges.clone();
    with_circle.insert(
        (module("mission/config"), module("mission/check")),
        "mission::check::line_column".into(),
    );
    assert_eq!(
        circles(&with_circle),
        vec![BTreeSet::from([
            module("mission/check"),
            module("mission/config")
        ])]
    );

    let code =
        code("use a::{b, c::{d as e, f}}; // use x::y;\nlet s = \"use z::w;\"; let c = '{';");
    assert_eq!(
        expand("a::{b, c::{d as e, f}}"),
        ["a::b", "a::c::d", "a::c::f"]
    );
    assert!(!code.contains("x::y") && !code.contains("z::w") && !code.contains("'{'"));
    assert_eq!(
        without_test_items("a\n#[cfg(test)]\nmod tests { fn f() { } }\nb"),
        "a\n\nb"
    );
}
