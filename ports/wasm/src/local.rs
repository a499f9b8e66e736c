//! Mutable statics for a single-threaded target.

use core::cell::RefCell;

/// A value in a `static` that the module's exports mutate.
///
/// `wasm32-unknown-unknown` without the `atomics` target feature runs one
/// thread, so sharing is never concurrent; the `RefCell` turns a reentrant
/// access (which no export makes) into `None` instead of aliasing.
pub struct Local<T>(RefCell<T>);

// SAFETY: without `atomics` the target has exactly one thread (checked
// below), so no two threads can reach the `RefCell`.
unsafe impl<T> Sync for Local<T> {}

#[cfg(target_feature = "atomics")]
compile_error!("swirl-wasm's statics assume one thread: build without the atomics feature");

impl<T> Local<T> {
    /// A cell holding `value`.
    pub const fn new(value: T) -> Self {
        Self(RefCell::new(value))
    }

    /// Runs `f` on the value; `None` if it is already borrowed.
    pub fn with<R>(&self, f: impl FnOnce(&mut T) -> R) -> Option<R> {
        self.0.try_borrow_mut().ok().map(|mut v| f(&mut v))
    }

    /// Address of the value in linear memory, for JavaScript views. Statics
    /// never move and the module never grows its memory, so it stays valid.
    pub fn as_ptr(&self) -> *mut T {
        self.0.as_ptr()
    }
}
