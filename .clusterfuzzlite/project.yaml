# ClusterFuzzLite project for polardual (the targets are in fuzz/, built by build.sh).
language: rust
# The crate is #![forbid(unsafe_code)], so memory errors cannot come from it: the address
# sanitizer is there because ClusterFuzzLite needs one, and it costs little; the targets
# find logic errors (every body panics on a violated exact identity). No memory or
# undefined-behaviour sanitizer is needed.
sanitizers:
  - address
