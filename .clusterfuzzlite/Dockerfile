# ClusterFuzzLite / OSS-Fuzz build image for polardual's cargo-fuzz targets.
# The base image brings a nightly Rust toolchain with cargo-fuzz.
FROM gcr.io/oss-fuzz-base/base-builder-rust
# zip packs the seed corpora (build.sh)
RUN apt-get update && apt-get install -y --no-install-recommends zip
COPY . $SRC/polardual
WORKDIR $SRC/polardual
COPY .clusterfuzzlite/build.sh $SRC/
