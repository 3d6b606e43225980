//! Batch jobs: a catalogue of products (glTF models in their variants and turntable frames, or
//! scene files) rendered from a job file (`docs/batch.md`), on this machine ([`local`]) or on
//! many through NATS JetStream ([`farm`], `docs/farm.md`).
//!
//! Every picture is a [`task::TaskSpec`]: its files by content hash and how to take it, so that
//! a picture made before is known to be up to date by its key, and a farm's worker builds it
//! from exactly the bytes the submitter read. A picture is rendered to its tiles' sums
//! ([`sums::Sums`]) and encoded where it is written, so that a frame made of bands on many
//! machines is the frame `sahne render` makes, to the bit.

#![deny(missing_docs)]

pub mod bundle;
pub mod farm;
pub mod job;
pub mod local;
pub mod pattern;
pub mod plan;
pub mod report;
pub mod sheet;
pub mod state;
pub mod sums;
pub mod task;
