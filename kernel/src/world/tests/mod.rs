//! Unit tests of the world that need its private parts: the worlds set up
//! in place, and the lazily rebuilt cell list.

mod in_place;
mod lazy_grid;
