//! The fuzz harnesses proper, shared by the cargo-fuzz targets (`fuzz_targets/`) and by the
//! regression test that replays saved inputs (`tests/fuzz_regressions.rs`), so that a finding
//! reproduces under plain `cargo test`.
//!
//! A finding is a crash, a hang, a leak (under the sanitizer) or a failed `assert!` here: the
//! asserts state what must hold whatever the input.
#![allow(dead_code)] // each target uses one harness

pub mod fmi3_exchange;
pub mod fmi3_sequence;
pub mod input;
pub mod panics;
pub mod sequence;
pub mod slave;
pub mod states;
