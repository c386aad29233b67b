//! navsim
