//! The guide's printed outputs are the tool's: every ```text block in README.md and docs/ that shows a command's
//! output is re-run through the real binary and compared line by line.
//!
//! Which blocks: a ```text block whose first line is `$ slosh ...` (or `$ cargo run --release -- ...`) is that
//! command's output; so is a ```text block that directly follows a ```sh block holding exactly one command. Other
//! text blocks (diagrams, file excerpts) are not outputs. A block with a line starting `(excerpt` holds selected
//! lines (so does one with a line `...`): each must appear in the output, in order. Otherwise the whole output must match.
//!
//! `SLOSH_BLESS_DOCS=1 cargo test -p slosh-cli --test cli docs::` writes the tool's output into every whole-output
//! block that differs (read the diff before committing it: a changed number is a changed result).
//!
//! Paths: commands run in a scratch directory; an argument naming a file of the repository is made absolute, and
//! `/tmp/slosh-NAME` outputs go to the scratch directory and are written back as `/tmp/slosh-NAME` when comparing.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::common::scratch;

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

struct Block {
    lang: String,
    lines: Vec<String>,
    /// 1-based line of the opening fence.
    line: usize,
}

fn blocks(text: &str) -> Vec<(Block, bool)> {
    // (block, directly after the previous block with only blank lines between)
    let mut out = Vec::new();
    let mut current: Option<Block> = None;
    let mut adjacent = false;
    let mut gap_is_blank = false;
    for (i, line) in text.lines().enumerate() {
        if let Some(block) = current.as_mut() {
            if line.starts_with("```") {
                out.push((current.take().unwrap(), adjacent));
                gap_is_blank = true;
            } else {
                block.lines.push(line.to_string());
            }
        } else if let Some(lang) = line.strip_prefix("```") {
            adjacent = gap_is_blank;
            current = Some(Block {
                lang: lang.trim().to_string(),
                lines: Vec::new(),
                line: i + 1,
            });
        } else if !line.trim().is_empty() {
            gap_is_blank = false;
        }
    }
    out
}

/// The one command of a ```sh block (continuation lines joined, a trailing `# comment` dropped), if it has one.
fn single_command(block: &Block) -> Option<String> {
    let mut joined = String::new();
    let mut commands = Vec::new();
    for line in &block.lines {
        let line = line.split(" #").next().unwrap_or("").trim_end();
        if line.trim().is_empty() || line.trim_start().starts_with('#') {
            continue;
        }
        if let Some(head) = line.strip_suffix('\\') {
            joined.push_str(head);
            joined.push(' ');
        } else {
            joined.push_str(line);
            commands.push(std::mem::take(&mut joined));
        }
    }
    (commands.len() == 1).then(|| commands.remove(0))
}

/// `slosh ARGS` or `cargo run --release -- ARGS` as the binary's arguments; anything else is not ours to run.
fn slosh_args(command: &str) -> Option<Vec<String>> {
    let rest = command
        .trim()
        .strip_prefix("slosh ")
        .or_else(|| command.trim().strip_prefix("cargo run --release -- "))
        .or_else(|| (command.trim() == "slosh").then_some(""))?;
    Some(rest.split_whitespace().map(str::to_string).collect())
}

fn run(args: &[String], dir: &Path) -> String {
    let args: Vec<String> = args
        .iter()
        .map(|a| {
            if let Some(name) = a.strip_prefix("/tmp/slosh-") {
                dir.join(name).display().to_string()
            } else if repo().join(a).exists() && (a.contains('/')) {
                repo().join(a).display().to_string()
            } else {
                a.clone()
            }
        })
        .collect();
    let out = Command::new(env!("CARGO_BIN_EXE_slosh"))
        .args(&args)
        .current_dir(dir)
        .output()
        .expect("run slosh");
    assert!(
        out.status.code() == Some(0),
        "slosh {args:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let dir_text = format!("{}/", dir.display());
    let repo_text = format!("{}/", repo().display());
    String::from_utf8_lossy(&out.stdout)
        .replace(&dir_text, "/tmp/slosh-")
        .replace(&repo_text, "")
}

/// Checks every output block of one file; returns how many were checked and what differed.
fn check_file(path: &Path, failures: &mut Vec<String>) -> usize {
    let text = std::fs::read_to_string(path).unwrap();
    let found = blocks(&text);
    let bless = std::env::var("SLOSH_BLESS_DOCS").as_deref() == Ok("1");
    let mut blessed: Vec<String> = text.lines().map(str::to_string).collect();
    let mut checked = 0;
    for (k, (block, adjacent)) in found.iter().enumerate() {
        if block.lang != "text" {
            continue;
        }
        let (command, expected): (String, &[String]) = match block.lines.first() {
            Some(first) if first.starts_with("$ ") => (first[2..].to_string(), &block.lines[1..]),
            _ => {
                let previous = k.checked_sub(1).map(|j| &found[j].0);
                match previous {
                    Some(sh) if *adjacent && sh.lang == "sh" => match single_command(sh) {
                        Some(c) => (c, &block.lines[..]),
                        None => continue,
                    },
                    _ => continue,
                }
            }
        };
        let Some(args) = slosh_args(&command) else {
            continue;
        };
        let dir = scratch("docs");
        let actual = run(&args, &dir);
        let actual: Vec<&str> = actual.lines().map(str::trim_end).collect();
        let where_ = format!("{}:{}", path.display(), block.line);
        let elided = |l: &str| l.starts_with("(excerpt") || l.trim() == "...";
        let excerpt = expected.iter().any(|l| elided(l));
        if excerpt {
            let mut at = 0;
            for line in expected.iter().filter(|l| !elided(l)) {
                let line = line.trim_end();
                match actual[at..].iter().position(|a| *a == line) {
                    Some(p) => at += p + 1,
                    None => {
                        failures.push(format!(
                            "{where_}: `{command}` no longer prints (in this order):\n{line}\n--- it prints:\n{}",
                            actual.join("\n")
                        ));
                        break;
                    }
                }
            }
        } else {
            let expected: Vec<&str> = expected.iter().map(|l| l.trim_end()).collect();
            if expected != actual {
                failures.push(format!(
                    "{where_}: the output of `{command}` differs from the guide\n--- guide:\n{}\n--- tool:\n{}",
                    expected.join("\n"),
                    actual.join("\n")
                ));
                // The block's output lines start after the fence, and after a `$ command` line if it has one.
                let first = block.line + usize::from(block.lines.len() > expected.len());
                let replacement = actual.iter().map(|l| l.to_string());
                blessed.splice(first..first + expected.len(), replacement);
                // Later blocks of this file shift: bless them on the next run.
                if bless {
                    break;
                }
            }
        }
        checked += 1;
    }
    if bless && blessed.join("\n") + "\n" != text {
        std::fs::write(path, blessed.join("\n") + "\n").unwrap();
    }
    checked
}

#[test]
fn printed_outputs_in_the_guide_are_the_tools() {
    let mut files = vec![repo().join("README.md")];
    let mut dirs = vec![repo().join("docs"), repo().join("examples")];
    while let Some(dir) = dirs.pop() {
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                dirs.push(path);
            } else if path.extension().is_some_and(|e| e == "md") {
                files.push(path);
            }
        }
    }
    let mut failures = Vec::new();
    let checked: usize = files.iter().map(|f| check_file(f, &mut failures)).sum();
    assert!(
        failures.is_empty(),
        "{}\n(SLOSH_BLESS_DOCS=1 writes the tool's output into the guide)",
        failures.join("\n\n")
    );
    assert!(
        checked >= 5,
        "only {checked} output blocks found: the block rule no longer matches the guide"
    );
}

/// The guide's table of units lists exactly the units the parser accepts, dimension by dimension.
#[test]
fn units_table_in_the_guide_is_the_parsers() {
    let text = std::fs::read_to_string(repo().join("docs/commands/tank.md")).unwrap();
    for dimension in slosh::units::Dimension::ALL {
        let row = text
            .lines()
            .find(|l| l.starts_with(&format!("| {} |", dimension)))
            .unwrap_or_else(|| panic!("docs/commands/tank.md has no units row for {}", dimension));
        // The symbols, without parenthesised notes; compared as the parser matches them.
        let mut cell = String::new();
        let mut depth = 0;
        for c in row.split('|').nth(2).unwrap().chars() {
            match c {
                '(' => depth += 1,
                ')' => depth -= 1,
                _ if depth == 0 => cell.push(c),
                _ => {}
            }
        }
        let listed: Vec<String> = cell
            .split(',')
            .map(|u| u.trim().replace("\\*", "").to_lowercase())
            .filter(|u| !u.is_empty())
            .collect();
        let mut listed_sorted = listed.clone();
        listed_sorted.sort();
        let mut accepted: Vec<String> = dimension
            .unit_symbols()
            .iter()
            .map(|u| u.to_string())
            .collect();
        accepted.sort();
        assert_eq!(
            listed_sorted, accepted,
            "units of {} in docs/commands/tank.md",
            dimension
        );
    }
}

/// The guide's fluid table lists every name and alias `--fluid` accepts.
#[test]
fn fluid_table_in_the_guide_lists_every_name_and_alias() {
    let text = std::fs::read_to_string(repo().join("docs/commands/fluids.md")).unwrap();
    for entry in slosh::fluid::builtin_fluids() {
        let row = text
            .lines()
            .find(|l| l.starts_with(&format!("| `{}` |", entry.name)))
            .unwrap_or_else(|| panic!("docs/commands/fluids.md has no row for {}", entry.name));
        for alias in &entry.aliases {
            assert!(
                row.contains(&format!("`{alias}`")),
                "alias {alias} of {} missing: {row}",
                entry.name
            );
        }
    }
}

/// mdBook's anchor for a heading: lower case, spaces to `-`, only alphanumerics, `-` and `_` kept.
fn slug(heading: &str) -> String {
    heading
        .trim()
        .to_lowercase()
        .chars()
        .filter_map(|c| match c {
            ' ' => Some('-'),
            c if c.is_alphanumeric() || c == '-' || c == '_' => Some(c),
            _ => None,
        })
        .collect()
}

fn anchors(text: &str) -> Vec<String> {
    let mut in_code = false;
    let mut out = Vec::new();
    for line in text.lines() {
        if line.starts_with("```") {
            in_code = !in_code;
        } else if !in_code && line.starts_with('#') {
            out.push(slug(line.trim_start_matches('#').replace('`', "").as_str()));
        }
    }
    out
}

/// The targets of `[text](target)` links outside code, with their line numbers.
fn links(text: &str) -> Vec<(usize, String)> {
    let mut in_code = false;
    let mut out = Vec::new();
    for (i, line) in text.lines().enumerate() {
        if line.starts_with("```") {
            in_code = !in_code;
            continue;
        }
        if in_code {
            continue;
        }
        let mut rest = line;
        while let Some(at) = rest.find("](") {
            let after = &rest[at + 2..];
            let Some(end) = after.find(')') else { break };
            out.push((i + 1, after[..end].to_string()));
            rest = &after[end..];
        }
    }
    out
}

/// Every relative link of the README and the guide names a file that exists, and every `#anchor` a heading of its
/// file; every chapter is in docs/SUMMARY.md. (What a link checker would do, as a test: CI has no network, and the
/// book builder from PyPI has no link-check plugin.)
#[test]
fn every_link_in_the_guide_resolves() {
    let mut files = vec![repo().join("README.md")];
    let mut dirs = vec![repo().join("docs"), repo().join("examples")];
    while let Some(dir) = dirs.pop() {
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                dirs.push(path);
            } else if path.extension().is_some_and(|e| e == "md") {
                files.push(path);
            }
        }
    }
    let summary = std::fs::read_to_string(repo().join("docs/SUMMARY.md")).unwrap();
    let mut broken = Vec::new();
    for file in &files {
        let text = std::fs::read_to_string(file).unwrap();
        let in_docs = file.starts_with(repo().join("docs"));
        if in_docs && !file.ends_with("SUMMARY.md") {
            let relative = file
                .strip_prefix(repo().join("docs"))
                .unwrap()
                .display()
                .to_string();
            if !summary.contains(&format!("]({relative})")) {
                broken.push(format!("{}: not in docs/SUMMARY.md", file.display()));
            }
        }
        for (line, target) in links(&text) {
            if target.contains("://") || target.starts_with("mailto:") {
                continue;
            }
            let (path_part, anchor) = match target.split_once('#') {
                Some((p, a)) => (p, Some(a)),
                None => (target.as_str(), None),
            };
            let resolved = if path_part.is_empty() {
                file.clone()
            } else {
                file.parent().unwrap().join(path_part)
            };
            if !resolved.exists() {
                broken.push(format!("{}:{line}: no file {target}", file.display()));
                continue;
            }
            if let Some(anchor) = anchor {
                let target_text = std::fs::read_to_string(&resolved).unwrap_or_default();
                if !anchors(&target_text).iter().any(|a| a == anchor) {
                    broken.push(format!(
                        "{}:{line}: no heading #{anchor} in {}",
                        file.display(),
                        resolved.display()
                    ));
                }
            }
        }
    }
    assert!(broken.is_empty(), "broken links:\n{}", broken.join("\n"));
}
