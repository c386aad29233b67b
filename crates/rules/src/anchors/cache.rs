//! Labels of unmodified training rows, computed once per (explainer, classifier) and shared by
//! all threads. Filling order cannot change a value (the classifier is a pure function), so the
//! cache never changes an output.

use std::sync::atomic::{AtomicI8, Ordering};

const UNKNOWN: i8 = i8::MIN;

/// One slot per training row; `UNKNOWN` until first predicted.
#[derive(Debug)]
pub struct LabelCache {
    slots: Vec<AtomicI8>,
}

impl LabelCache {
    pub fn new(n_rows: usize) -> Self {
        LabelCache {
            slots: (0..n_rows).map(|_| AtomicI8::new(UNKNOWN)).collect(),
        }
    }

    #[inline]
    pub fn get(&self, row: u32) -> Option<i8> {
        let v = self.slots[row as usize].load(Ordering::Relaxed);
        (v != UNKNOWN).then_some(v)
    }

    #[inline]
    pub fn set(&self, row: u32, label: i8) {
        if label != UNKNOWN {
            self.slots[row as usize].store(label, Ordering::Relaxed);
        }
    }
}
