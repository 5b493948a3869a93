//! FMI 2.0 plumbing.
