//! Build script: link options of the command-line binary only. They are passed with
//! `cargo:rustc-link-arg-bins`, so none reaches the library, the tests, the benches, the
//! examples, the build scripts and proc-macros of the dependencies, the fuzz targets or the
//! Python extension (other targets, or other packages). On other targets than
//! `*-linux-gnu` it does nothing.
//!
//! Why (BENCHMARKS.md, start-up): `polardual hull` of a small file is decided by the cost
//! of starting the process, and most of that was the dynamic loader's.
//! - `-no-pie`: the executable is linked at a fixed address. rustc links a
//!   position-independent executable by default, whose ~7 300 relative relocations the
//!   loader applies at every start (~35 page faults); a fixed-address executable has none.
//!   The later `-no-pie` on the link line overrides rustc's `-pie`.
//! - `-static`, glibc linked in: no loader at all, and no mapping and relocating of libc,
//!   libm and libgcc_s at every start. rustc's link line names the system libraries with
//!   `-Bdynamic -lgcc_s -lutil -lrt -lpthread -lm -ldl -lc` (the link directives of the
//!   standard library built without `crt-static`), so `-static` alone would mix dynamic
//!   libraries into a static executable. For the executable's link only, a directory of
//!   `libNAME.so` linker scripts, searched first, turns each of these into the static
//!   archive (`INPUT(/…/libc.a)`; `gcc_s`, the unwinder, into `libgcc_eh.a`, the unwinder
//!   rustc links with `crt-static`). The alternative, `-C target-feature=+crt-static`, is a
//!   compiler flag of every crate, proc-macros included (which cannot be built with it).
//!   If an archive is missing (`cc -print-file-name` does not find it), or when
//!   cross-compiling (`cc` would name the host's archives), the executable is linked
//!   dynamically, without `-pie` (a `cargo:warning` says so).

use std::path::{Path, PathBuf};

/// The libraries of rustc's link line and the static archive that replaces each.
const ARCHIVES: [(&str, &str); 7] = [
    ("gcc_s", "libgcc_eh.a"),
    ("util", "libutil.a"),
    ("rt", "librt.a"),
    ("pthread", "libpthread.a"),
    ("m", "libm.a"),
    ("dl", "libdl.a"),
    ("c", "libc.a"),
];

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    let os = std::env::var("CARGO_CFG_TARGET_OS").unwrap_or_default();
    let env = std::env::var("CARGO_CFG_TARGET_ENV").unwrap_or_default();
    if os != "linux" || env != "gnu" {
        return;
    }
    println!("cargo:rustc-link-arg-bins=-no-pie");
    let Some(out) = std::env::var_os("OUT_DIR").map(PathBuf::from) else {
        return;
    };
    if std::env::var("HOST").ok() != std::env::var("TARGET").ok() {
        println!("cargo:warning=polardual is linked dynamically: cross-compiling");
        println!("cargo:rustc-env=POLARDUAL_EXE_LINK=dynamic");
        return;
    }
    match static_scripts(&out) {
        Ok(dir) => {
            println!("cargo:rustc-link-arg-bins=-static");
            println!("cargo:rustc-link-arg-bins=-L{}", dir.display());
            println!("cargo:rustc-env=POLARDUAL_EXE_LINK=static");
        }
        Err(why) => {
            println!("cargo:warning=polardual is linked dynamically: {why}");
            println!("cargo:rustc-env=POLARDUAL_EXE_LINK=dynamic");
        }
    }
}

/// Writes the `libNAME.so` linker scripts into `OUT_DIR/static` and returns that directory.
fn static_scripts(out: &Path) -> Result<PathBuf, String> {
    let dir = out.join("static");
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    for (name, archive) in ARCHIVES {
        let path = find_archive(archive)?;
        let script = format!("INPUT({})\n", path.display());
        let file = dir.join(format!("lib{name}.so"));
        std::fs::write(&file, script).map_err(|e| format!("{}: {e}", file.display()))?;
    }
    Ok(dir)
}

/// The absolute path of a static archive as the C compiler driver (rustc's linker) finds it.
fn find_archive(archive: &str) -> Result<PathBuf, String> {
    let output = std::process::Command::new("cc")
        .arg(format!("-print-file-name={archive}"))
        .output()
        .map_err(|e| format!("cc -print-file-name={archive}: {e}"))?;
    let printed = String::from_utf8_lossy(&output.stdout);
    // not found: cc prints the bare name back
    let path = Path::new(printed.trim());
    if !output.status.success() || !path.is_absolute() {
        return Err(format!("no {archive} (cc -print-file-name)"));
    }
    std::fs::canonicalize(path).map_err(|e| format!("{}: {e}", path.display()))
}
