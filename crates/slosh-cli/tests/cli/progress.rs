//! The progress bar on a real terminal: `slosh fly` run on a pseudo-terminal (util-linux `script`, part of every
//! Debian system) draws its one-line bar on stderr through the flight, the closed loop and the files, clears it
//! before the summary, and prints the same summary as without a terminal, where nothing but the summary is written.

use std::process::Command;

use super::common::*;

/// `script`'s path, or a failure that says how to install it.
fn script() -> &'static str {
    let found = Command::new("script")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    assert!(
        found,
        "util-linux `script` is needed to give slosh a terminal: `apt-get install bsdutils`"
    );
    "script"
}

#[test]
fn fly_draws_its_bar_on_a_terminal_and_clears_it_before_the_summary() {
    let dir = scratch("progress");
    let bin = env!("CARGO_BIN_EXE_slosh");
    let tty_out = dir.join("tty");
    let command = format!("{bin} fly --step 5s --out {}", tty_out.display());
    // -q: no start and end lines, -e: the child's exit status, -f: flush at once; the typescript is discarded and
    // the terminal's output read from script's stdout.
    let out = Command::new(script())
        .args(["-qefc", &command, "/dev/null"])
        .stdin(std::process::Stdio::null())
        .output()
        .expect("run script");
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    let clear = "\r\x1b[2K";
    // The bar redraws in place (a carriage return and an erase, never a new line), from the flight to the report;
    // each kind of work is drawn as it begins, however soon after the last redraw.
    let first_summary = text.find("voyager-1973: ").expect("the summary");
    let bars = &text[..first_summary];
    assert!(bars.starts_with(clear), "{bars:?}");
    assert!(!bars.contains('\n'), "the bar wrote a new line: {bars:?}");
    for phase in [
        "flying",
        "closed loop",
        "timeline.csv",
        "plots/",
        "report.html",
    ] {
        assert!(bars.contains(phase), "no '{phase}' in the bar: {bars:?}");
    }
    for drawn in bars.split(clear).filter(|b| !b.is_empty()) {
        assert!(drawn.starts_with('['), "{drawn:?}");
        assert!(drawn.len() < 120, "longer than a terminal line: {drawn:?}");
    }
    // Cleared just before the summary, which is the plain run's (the terminal ends lines with CR LF).
    assert!(bars.ends_with(clear), "{bars:?}");
    let summary = text[first_summary..].replace("\r\n", "\n");
    let plain_out = dir.join("plain");
    let plain = slosh(&["fly", "--step", "5s", "--out", plain_out.to_str().unwrap()]);
    assert_eq!(plain.status.code(), Some(0));
    assert!(
        plain.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&plain.stderr)
    );
    let plain_summary = String::from_utf8(plain.stdout).unwrap();
    assert_eq!(
        summary,
        plain_summary.replace(plain_out.to_str().unwrap(), tty_out.to_str().unwrap())
    );
    assert_eq!(
        std::fs::read(tty_out.join("timeline.csv")).unwrap(),
        std::fs::read(plain_out.join("timeline.csv")).unwrap()
    );
}
