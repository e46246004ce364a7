//! The start-up of the `polardual` executable (issue 11: small files are decided by the
//! cost of starting the process). `build.rs` links it at a fixed address and statically on
//! `*-linux-gnu`, so that no dynamic loader runs and no relocation is applied at start;
//! this reads the executable's ELF header and program headers and checks that it is so.
//! (How much it saves is measured in BENCHMARKS.md, not here.)
//!
//! Expected values: the ELF-64 format (System V ABI, "Object Files"): `e_type` at byte 16
//! is 2 (`ET_EXEC`, a fixed-address executable) rather than 3 (`ET_DYN`, which a
//! position-independent executable is); the program headers (`e_phoff` at byte 32,
//! `e_phentsize` at 54, `e_phnum` at 56) hold no `PT_INTERP` (3: the path of the dynamic
//! loader) and no `PT_DYNAMIC` (2: the dynamic section, with the shared libraries needed).

/// `u16` little-endian at `at`.
fn u16_at(b: &[u8], at: usize) -> usize {
    usize::from(u16::from_le_bytes([b[at], b[at + 1]]))
}

/// The ELF type and the program header types of the executable.
fn elf_types(bytes: &[u8]) -> (usize, Vec<u32>) {
    // "\x7fELF", 64-bit (class 2), little-endian (data 1): x86-64 and aarch64 Linux
    assert_eq!(&bytes[..4], b"\x7fELF", "not an ELF file");
    assert_eq!((bytes[4], bytes[5]), (2, 1), "not ELF-64 little-endian");
    let e_type = u16_at(bytes, 16);
    let phoff = usize::try_from(u64::from_le_bytes(bytes[32..40].try_into().unwrap())).unwrap();
    let (phentsize, phnum) = (u16_at(bytes, 54), u16_at(bytes, 56));
    let types = (0..phnum)
        .map(|i| {
            let at = phoff + i * phentsize;
            u32::from_le_bytes(bytes[at..at + 4].try_into().unwrap())
        })
        .collect();
    (e_type, types)
}

/// Static, and fixed-address, where build.rs found the static archives (on Debian, in
/// `libc6-dev` and `libgcc-*-dev`, which any C toolchain that links Rust programs has); where
/// it did not (it says so in a `cargo:warning` and in `POLARDUAL_EXE_LINK`), at least
/// fixed-address, with the dynamic loader.
#[cfg(all(target_os = "linux", target_env = "gnu"))]
#[test]
fn the_executable_is_static_and_not_position_independent() {
    let path = env!("CARGO_BIN_EXE_polardual");
    let bytes = std::fs::read(path).expect("the executable reads");
    let (e_type, types) = elf_types(&bytes);
    assert_eq!(
        e_type, 2,
        "{path}: ELF type {e_type}, not ET_EXEC (2): linked with -pie?"
    );
    assert!(!types.is_empty(), "{path}: no program headers");
    let linked_static = env!("POLARDUAL_EXE_LINK") == "static";
    assert_eq!(
        !types.contains(&3),
        linked_static,
        "{path}: PT_INTERP (a dynamic loader runs at start) contradicts build.rs's `{}`",
        env!("POLARDUAL_EXE_LINK")
    );
    assert_eq!(
        !types.contains(&2),
        linked_static,
        "{path}: PT_DYNAMIC (shared libraries) contradicts build.rs's `{}`",
        env!("POLARDUAL_EXE_LINK")
    );
    // PT_LOAD (1) segments: what the kernel maps
    assert!(types.contains(&1), "{path}: no PT_LOAD segment");
}

/// The test's own reading of the header, on an executable that is known to be dynamic: a
/// test binary (this one) is linked by rustc's defaults, position-independent (`ET_DYN`)
/// with a `PT_INTERP`, as build.rs leaves every target but the `polardual` executable.
#[cfg(all(target_os = "linux", target_env = "gnu"))]
#[test]
fn the_header_reading_sees_a_dynamic_executable() {
    let me = std::env::current_exe().expect("the test binary's path");
    let bytes = std::fs::read(&me).expect("the test binary reads");
    let (e_type, types) = elf_types(&bytes);
    assert_eq!(e_type, 3, "{}: the test binary is not ET_DYN", me.display());
    assert!(types.contains(&3) && types.contains(&2), "{}", me.display());
}
