//! `polardual`: the command-line front end. It only parses, calls the library and prints;
//! no mathematics lives here. See `DESIGN.md` for the stable interface.
//!
//! Exit status: 0 everything held / was computed, 1 an identity or a comparison failed,
//! 2 bad input or usage (one `error:` line on stderr).
#![forbid(unsafe_code)]
#![warn(missing_docs)]

mod cli;

use clap::Parser;
use cli::args::{Cli, Command, InertiaArg};
use cli::common::{usage_error, Limits, LIMITS};
use polardual::cdv::InertiaMethod;
use polardual::io;
use polardual::wachspress::Options;
use std::process::ExitCode;

/// The allocator of the command-line tool: per-thread heaps, so the batch pipeline's
/// threads do not queue on one allocator lock (measured with glibc's malloc: two threads
/// formatting exact values spent a third of their time in its lock, BENCHMARKS.md).
#[global_allocator]
static ALLOC: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn main() -> ExitCode {
    // `hull FILE [--out F]` without clap's parser (the same values; see `quick_hull`)
    let args: Vec<std::ffi::OsString> = std::env::args_os().collect();
    let quick = Cli::quick_hull(&args);
    // clap prints help/version with status 0 and usage errors with status 2
    let cli = match quick.map_or_else(|| Cli::try_parse_from(&args), Ok) {
        Ok(c) => c,
        Err(e) => {
            use clap::error::ErrorKind;
            if matches!(
                e.kind(),
                ErrorKind::DisplayHelp
                    | ErrorKind::DisplayVersion
                    | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
            ) {
                e.exit()
            }
            // one `error:` line (DESIGN.md), without clap's usage block
            let text = e.to_string();
            let lines: Vec<&str> = text
                .lines()
                .take_while(|l| !l.trim().is_empty() && !l.starts_with("Usage:"))
                .map(str::trim)
                .collect();
            let msg = lines.join(" ");
            eprintln!("error: {}", msg.trim_start_matches("error: "));
            return ExitCode::from(2);
        }
    };
    // A write beyond the file-size limit (`ulimit -f`) must fail with EFBIG and be
    // reported, not kill the process halfway through a file: catch SIGXFSZ.
    let _ = signal_hook::flag::register(
        signal_hook::consts::SIGXFSZ,
        std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false)),
    );
    let algorithm = match &cli.command {
        Command::Hull { algorithm, .. } => algorithm.to_lib(),
        _ => polardual::polytope::HullAlgorithm::Auto,
    };
    let _ = LIMITS.set(Limits {
        read: io::ReadLimits {
            max_file_bytes: cli.max_input_bytes,
            ..io::ReadLimits::default()
        },
        hull: polardual::polytope::Limits {
            max_dd_work: cli.max_dd_work,
            max_dd_rays: cli.max_dd_rays,
            algorithm,
            ..polardual::polytope::Limits::default()
        },
    });
    match cli.command {
        Command::Verify {
            json,
            emit,
            threads,
            shard,
        } => {
            if let Some(dir) = emit {
                if let Err(e) = polardual::check::emit_corpus(&dir) {
                    return usage_error(&e);
                }
            }
            cli::verify::verify(json, threads, shard)
        }
        Command::Hull {
            file,
            out,
            max_face_work,
            ..
        } => cli::hull::hull(&file, out, max_face_work),
        Command::Dual {
            file,
            at,
            out,
            max_simplices,
            interval,
        } => cli::dual::dual(&file, at.as_deref(), out, max_simplices, interval),
        Command::Coords {
            file,
            at,
            points,
            gradient,
            float,
            extend,
            json,
            max_simplices,
            threads,
            shard,
            interval,
        } => cli::coords::coords(&cli::coords::CoordsArgs {
            file,
            at,
            points,
            opts: Options { gradient, extend },
            float,
            json,
            max_simplices,
            threads,
            shard,
            interval,
        }),
        Command::Golden {
            file,
            points,
            output,
            gradient,
            extend,
            notes,
            max_simplices,
        } => cli::golden::golden(&cli::golden::GoldenArgs {
            file,
            points,
            output,
            opts: polardual::oracle::golden::GoldenOptions { extend, gradient },
            notes,
            max_simplices,
        }),
        Command::Cone {
            file,
            vector,
            json,
            interval,
        } => cli::cone::cone(&file, &vector, json, interval),
        Command::Cdv {
            file,
            json,
            certificate,
            no_inertia,
            inertia,
            max_simplices,
            max_facets_at_vertex,
            max_ldl_operations,
            max_schur_work,
            matrix,
        } => cli::cdv::cdv(
            &file,
            json,
            certificate.as_deref(),
            max_simplices,
            max_facets_at_vertex,
            &polardual::cdv::InertiaLimits {
                max_ldl_operations,
                max_schur_work,
            },
            (!no_inertia).then_some(match inertia {
                InertiaArg::Auto => InertiaMethod::Auto,
                InertiaArg::Ldl => InertiaMethod::Ldl,
                InertiaArg::Schur => InertiaMethod::Schur,
            }),
            matrix,
        ),
        Command::Draw {
            file,
            at,
            field,
            output,
            max_vertices,
            grid,
        } => cli::draw::draw(
            &file,
            at.as_deref(),
            field,
            &output,
            &polardual::draw::DrawOptions {
                max_vertices,
                grid,
                ..Default::default()
            },
        ),
        Command::Check {
            file,
            points,
            values,
            tol,
            widen,
            relative,
            weights,
            gradients,
            extend,
            json,
            golden,
            max_simplices,
            threads,
            shard,
        } => cli::check::check(&cli::check::CheckArgs {
            file,
            points,
            values,
            gradients,
            golden,
            certified: matches!(tol, cli::args::TolArg::Certified),
            widen,
            opts: polardual::oracle::Options {
                tol: match tol {
                    cli::args::TolArg::Value(t) => t,
                    cli::args::TolArg::Certified => polardual::oracle::DEFAULT_TOL,
                },
                relative,
                weights,
                extend,
            },
            json,
            max_simplices,
            threads,
            shard,
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The quick `hull` parse gives exactly what clap gives (compared through `Debug`, all
    /// fields with the defaults clap fills in), and declines everything else.
    #[test]
    fn quick_hull_is_what_clap_parses() {
        let argv = |a: &[&str]| -> Vec<std::ffi::OsString> {
            std::iter::once("polardual")
                .chain(a.iter().copied())
                .map(Into::into)
                .collect()
        };
        for a in [
            &["hull", "cube.ext"][..],
            &["hull", "cube.ext", "--out", "ine"],
            &["hull", "x.ine", "--out", "ext"],
            &["hull", "--out", "json", "p.json"],
            &["hull", "a b.ext", "--out=json"],
        ] {
            let quick = Cli::quick_hull(&argv(a)).expect("quick");
            let clap = Cli::try_parse_from(argv(a)).expect("clap");
            assert_eq!(format!("{quick:?}"), format!("{clap:?}"), "{a:?}");
        }
        for a in [
            &["hull"][..],
            &["hull", "-"],
            &["hull", ""],
            &["hull", "", "--out", "ine"],
            &["hull", "a.ext", "b.ext"],
            &["hull", "a.ext", "--out"],
            &["hull", "a.ext", "--out", "INE"],
            &["hull", "a.ext", "--out", "ine", "--out", "ext"],
            &["hull", "a.ext", "--algorithm", "dd"],
            &["hull", "a.ext", "--max-dd-work", "5"],
            &["hull", "a.ext", "--max-face-work", "5"],
            &["hull", "--", "a.ext"],
            &["hull", "a.ext", "--help"],
            &["dual", "a.ext"],
            &["--max-dd-work", "5", "hull", "a.ext"],
        ] {
            assert!(Cli::quick_hull(&argv(a)).is_none(), "{a:?}");
        }
    }
}
