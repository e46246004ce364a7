# An example ClusterFuzzLite workflow: fuzz each pull request for 10 minutes with the
# targets built by .clusterfuzzlite/build.sh (not run by this repository's own CI, .ci/run).
name: ClusterFuzzLite PR fuzzing
on:
  pull_request:
    paths: ["src/**", "fuzz/**", ".clusterfuzzlite/**"]
permissions: read-all
jobs:
  PR:
    runs-on: ubuntu-latest
    concurrency:
      group: ${{ github.workflow }}-${{ github.ref }}
      cancel-in-progress: true
    steps:
      - name: Build fuzzers
        id: build
        uses: google/clusterfuzzlite/actions/build_fuzzers@v1
        with:
          language: rust
          sanitizer: address
      - name: Run fuzzers
        id: run
        uses: google/clusterfuzzlite/actions/run_fuzzers@v1
        with:
          github-token: ${{ secrets.GITHUB_TOKEN }}
          fuzz-seconds: 600
          mode: code-change
          sanitizer: address
