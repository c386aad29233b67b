//! Anchors: local rules (anchor-exp 0.0.2.0 semantics).
