//! The progress throttle: readers and writers report `(done_bytes, total_bytes)` through it,
//! at most about 200 times per file, so a progress bar costs nothing measurable.

/// Calls a progress callback at most about 200 times over `total` bytes.
pub(crate) struct Throttle<'a> {
    total: u64,
    step: u64,
    next: u64,
    callback: &'a mut dyn FnMut(u64, u64),
}

impl<'a> Throttle<'a> {
    /// A throttle over `total` bytes.
    pub(crate) fn new(total: u64, callback: &'a mut dyn FnMut(u64, u64)) -> Self {
        Self { total, step: (total / 200).max(1), next: 0, callback }
    }

    /// Reports `done` bytes if enough progress was made since the last report.
    pub(crate) fn report(&mut self, done: u64) {
        if done >= self.next {
            (self.callback)(done.min(self.total), self.total);
            self.next = done + self.step;
        }
    }

    /// Reports completion.
    pub(crate) fn finish(&mut self) {
        (self.callback)(self.total, self.total);
    }
}
