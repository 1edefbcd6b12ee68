//! The memory a flight really takes, measured by allocation: the test build of the command-line tool counts every
//! byte it allocates ([`Counting`], its global allocator), and the test flies `slosh fly` in a process of its own
//! at two steps. The difference of the two peaks over the difference of the rows is the heap a row costs, whatever
//! the fixed part (the figures' pixels, the fill tables, the program); the budget's count per row must cover it, by
//! at most 25 %.
//!
//! Counting allocations rather than sampling the resident size gives the same number on every run and machine. The
//! resident size adds the allocator's own bookkeeping (about 16 B per allocation: one per row, its modes); the
//! performance guide gives both.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

/// The system allocator, counting the bytes live now and the most live since [`reset_peak`].
pub struct Counting;

static LIVE: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);

fn grew(bytes: usize) {
    let live = LIVE.fetch_add(bytes, Ordering::Relaxed) + bytes;
    PEAK.fetch_max(live, Ordering::Relaxed);
}

// SAFETY: every call is the system allocator's, with the same arguments; only counters are added.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        // SAFETY: the caller's layout, passed on.
        let p = unsafe { System.alloc(layout) };
        if !p.is_null() {
            grew(layout.size());
        }
        p
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        // SAFETY: the caller's layout, passed on.
        let p = unsafe { System.alloc_zeroed(layout) };
        if !p.is_null() {
            grew(layout.size());
        }
        p
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: a pointer this allocator gave, with its layout.
        unsafe { System.dealloc(ptr, layout) };
        LIVE.fetch_sub(layout.size(), Ordering::Relaxed);
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        // SAFETY: a pointer this allocator gave, with its layout and a valid new size.
        let p = unsafe { System.realloc(ptr, layout, new_size) };
        if !p.is_null() {
            // Counted as the new block alongside the old, as a copying reallocation holds both for a moment.
            grew(new_size);
            LIVE.fetch_sub(layout.size(), Ordering::Relaxed);
        }
        p
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// Starts a new peak from the bytes live now.
pub fn reset_peak() {
    PEAK.store(LIVE.load(Ordering::Relaxed), Ordering::Relaxed);
}

/// The most bytes live since [`reset_peak`].
pub fn peak() -> usize {
    PEAK.load(Ordering::Relaxed)
}

/// The environment variable that marks the process the test starts for itself.
const CHILD_VAR: &str = "SLOSH_ALLOCATION_TEST_CHILD";

/// Runs the test `name` alone in a new process of this test binary (the counters are the process's, and other
/// tests run on other threads), and passes its output on; `true` in that process, where the test does its work.
pub fn in_own_process(name: &str) -> bool {
    if std::env::var_os(CHILD_VAR).is_some() {
        return true;
    }
    let out = std::process::Command::new(std::env::current_exe().unwrap())
        .args([name, "--exact", "--nocapture", "--test-threads=1"])
        .env(CHILD_VAR, "1")
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    println!("{stdout}");
    assert!(
        out.status.success() && stdout.contains("1 passed"),
        "{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    false
}

/// The peak bytes allocated while `slosh fly` runs with `args`.
pub fn peak_of_fly(args: &[&str]) -> usize {
    use clap::Parser;
    let words = ["slosh", "fly"].into_iter().chain(args.iter().copied());
    let crate::args::Command::Fly(args) = crate::args::Cli::try_parse_from(words).unwrap().command
    else {
        unreachable!("a fly command line")
    };
    reset_peak();
    crate::commands::fly::run(&args).unwrap();
    peak()
}

/// The peak bytes allocated while `slosh stability` runs with `args`.
pub fn peak_of_stability(args: &[&str]) -> usize {
    use clap::Parser;
    let words = ["slosh", "stability"]
        .into_iter()
        .chain(args.iter().copied());
    let crate::args::Command::Stability(args) =
        crate::args::Cli::try_parse_from(words).unwrap().command
    else {
        unreachable!("a stability command line")
    };
    reset_peak();
    crate::commands::stability::run(&args).unwrap();
    peak()
}
