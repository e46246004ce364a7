//! Progress reports of long computations (hulls, duals, CdV matrices, point batches).
//!
//! The library never draws anything: a long step calls [`Progress::report`] with a stage
//! name, the work done and the work expected, and the caller (the CLI's progress bar on a
//! terminal) decides what to show. [`Progress::none`] ignores every report, so code paths
//! that take a `&Progress` cost one branch when nobody listens.

/// The callback behind a [`Progress`]: `hook(stage, done, total)`.
type Hook<'a> = &'a (dyn Fn(&str, u64, u64) + Sync);

/// A sink for progress reports; cheap to pass by reference.
#[derive(Clone, Copy, Default)]
pub struct Progress<'a> {
    hook: Option<Hook<'a>>,
}

impl std::fmt::Debug for Progress<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Progress")
            .field("listening", &self.hook.is_some())
            .finish()
    }
}

impl<'a> Progress<'a> {
    /// Reports go nowhere.
    pub const fn none() -> Progress<'static> {
        Progress { hook: None }
    }

    /// Reports go to `hook(stage, done, total)`; `total` 0 means "unknown".
    pub fn new(hook: &'a (dyn Fn(&str, u64, u64) + Sync)) -> Progress<'a> {
        Progress { hook: Some(hook) }
    }

    /// `true` if somebody listens (so a caller may skip computing a costly total).
    pub fn is_listening(&self) -> bool {
        self.hook.is_some()
    }

    /// Reports `done` of `total` units of the stage `stage` (`total` 0: unknown).
    pub fn report(&self, stage: &str, done: u64, total: u64) {
        if let Some(h) = self.hook {
            h(stage, done, total);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Progress;
    use std::sync::Mutex;

    #[test]
    fn reports_reach_the_hook_and_none_ignores_them() {
        let seen = Mutex::new(Vec::new());
        let hook = |s: &str, d: u64, t: u64| seen.lock().unwrap().push((s.to_string(), d, t));
        let p = Progress::new(&hook);
        assert!(p.is_listening());
        p.report("hull", 3, 10);
        Progress::none().report("ignored", 1, 1);
        assert!(!Progress::none().is_listening());
        assert_eq!(*seen.lock().unwrap(), vec![("hull".to_string(), 3, 10)]);
    }
}
