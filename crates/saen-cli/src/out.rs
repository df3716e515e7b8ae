//! Standard output that a closed pipe does not crash: `saen … | head` closes
//! the pipe after ten lines, and `println!` would panic on the next write
//! (exit 101). `out!` and `outln!` write
//! through [`write`], which ends the process quietly (exit 0) on a broken
//! pipe and with a message (exit 1) on any other write error.

use std::io::Write as _;

/// Writes formatted text to standard output, or exits (see the module).
pub fn write(args: std::fmt::Arguments<'_>) {
    let mut stdout = std::io::stdout().lock();
    if let Err(e) = stdout.write_fmt(args).and_then(|()| stdout.flush()) {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            std::process::exit(0);
        }
        eprintln!("error: cannot write to standard output: {e}");
        std::process::exit(1);
    }
}

/// `print!` that survives a closed pipe.
macro_rules! out {
    ($($arg:tt)*) => { $crate::out::write(format_args!($($arg)*)) };
}

/// `println!` that survives a closed pipe.
macro_rules! outln {
    () => { $crate::out::write(format_args!("\n")) };
    ($($arg:tt)*) => { $crate::out::write(format_args!("{}\n", format_args!($($arg)*))) };
}
