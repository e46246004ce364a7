//! `polardual-checker FILE...`: one line per file, exit 0 (all ok), 1 (a check failed),
//! 2 (a file unreadable or malformed, or bad usage).

#![forbid(unsafe_code)]

use std::io::Write;
use std::process::ExitCode;

fn main() -> ExitCode {
    let files: Vec<String> = std::env::args().skip(1).collect();
    if files.is_empty() || files.iter().any(|f| f == "-h" || f == "--help") {
        eprintln!("error: usage: polardual-checker FILE... (each a polardual JSON document: cdv certificate, coords --json or cone --json output, golden file)");
        return ExitCode::from(2);
    }
    let mut failed = false;
    let mut malformed = false;
    // a closed pipe (`checker … | head -1`) only ends the printing: every file is still
    // checked and the exit status still says how they fared
    let mut stdout_open = true;
    for f in &files {
        let text = match std::fs::read_to_string(f) {
            Ok(t) => t,
            Err(e) => {
                eprintln!("error: {f}: cannot read: {e}");
                malformed = true;
                continue;
            }
        };
        match polardual_checker::check_str(&text) {
            Ok(o) => {
                if stdout_open {
                    if let Err(e) = writeln!(std::io::stdout().lock(), "{f}: {}", o.line()) {
                        stdout_open = false;
                        if e.kind() != std::io::ErrorKind::BrokenPipe {
                            eprintln!("error: standard output: {e}");
                            malformed = true;
                        }
                    }
                }
                failed |= !o.ok();
            }
            Err(e) => {
                eprintln!("error: {f}: {e}");
                malformed = true;
            }
        }
    }
    ExitCode::from(if malformed {
        2
    } else if failed {
        1
    } else {
        0
    })
}
