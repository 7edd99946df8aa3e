//! Progress on stderr that never breaks stdout's tables: on a terminal, one status line
//! redrawn in place and erased when done; when stderr is not a terminal (a log, a pipe),
//! nothing but a line at the start and one at the end.

use std::io::{IsTerminal, Write};

/// A task of `total` steps.
pub struct Progress {
    what: &'static str,
    total: usize,
    done: usize,
    tty: bool,
}

impl Progress {
    pub fn new(what: &'static str, total: usize) -> Progress {
        let tty = std::io::stderr().is_terminal();
        if !tty {
            eprintln!("xtask: {what}: {total} steps");
        }
        Progress {
            what,
            total,
            done: 0,
            tty,
        }
    }

    /// The next step, named `item`.
    pub fn step(&mut self, item: &str) {
        self.done += 1;
        if self.tty {
            let mut e = std::io::stderr();
            let _ = write!(
                e,
                "\r\x1b[2Kxtask: {} {}/{} {item}",
                self.what, self.done, self.total
            );
            let _ = e.flush();
        }
    }

    /// Erases the status line before stdout prints (a terminal shows both streams).
    pub fn clear(&self) {
        if self.tty {
            let mut e = std::io::stderr();
            let _ = write!(e, "\r\x1b[2K");
            let _ = e.flush();
        }
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        self.clear();
        if !self.tty {
            eprintln!("xtask: {}: done ({}/{})", self.what, self.done, self.total);
        }
    }
}
