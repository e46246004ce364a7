#!/bin/bash -eu
# Builds every cargo-fuzz target of polardual into $OUT, with its committed corpus as the
# seed corpus ($OUT/<target>_seed_corpus.zip). Run by ClusterFuzzLite / OSS-Fuzz inside the
# image of .clusterfuzzlite/Dockerfile, where $SRC, $OUT and $SANITIZER are set.
#
# The crate is #![forbid(unsafe_code)]: the sanitizer only instruments the libFuzzer
# harness, so `SANITIZER=none` (cargo fuzz's `-s none`) is as good for finding bugs; it is
# what a local run uses:
#   SRC=/tmp/src OUT=/tmp/out SANITIZER=none RUSTC_BOOTSTRAP=1 bash .clusterfuzzlite/build.sh
# (with $SRC/polardual the repository, e.g. a symlink to it).
cd "$SRC/polardual/fuzz"

flags=(--release)
case "${SANITIZER:-address}" in
    none) flags+=(--sanitizer none) ;;
    address) ;;  # cargo fuzz's default
    *) flags+=(--sanitizer "$SANITIZER") ;;
esac
cargo fuzz build "${flags[@]}"

bin=target/x86_64-unknown-linux-gnu/release
mkdir -p "$OUT"
# example_* targets are templates for users (see fuzz/fuzz_targets/example_user.rs)
for target in $(cargo fuzz list | grep -v "^example_"); do
    cp "$bin/$target" "$OUT/"
    if [ -d "corpus/$target" ] && [ -n "$(ls -A "corpus/$target")" ]; then
        rm -f "$OUT/${target}_seed_corpus.zip"
        # -j: flat archive of the files, as libFuzzer wants a seed corpus
        (cd "corpus/$target" && zip -q -j "$OUT/${target}_seed_corpus.zip" ./*)
    fi
done
