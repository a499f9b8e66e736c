//! Physics and integration tests of swirl live in `tests/tests/`.
