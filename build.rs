//! Build script: link options of the command-line binary only (none reach the library, the
//! tests, the benches, the examples, the build scripts and proc-macros of the dependencies,
//! the fuzz targets or the Python extension, which are other targets or other packages).
//!
//! `-no-pie`: the `polardual` executable is linked at a fixed address. rustc links a
//! position-independent executable by default, whose ~7 300 relative relocations the
//! dynamic loader applies at every start (about 40 page faults of a run that does only
//! ~270, BENCHMARKS.md); a fixed-address executable has none. The later `-no-pie` on the
//! link line overrides rustc's `-pie`. Only the executable's load address is fixed: the
//! shared libraries, the stack and the heap stay randomized.

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rustc-link-arg-bins=-no-pie");
}
