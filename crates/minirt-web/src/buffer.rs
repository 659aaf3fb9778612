//! Memory shared with the page: blocks it asks for (to copy scene text,
//! files and sums in) and the answer of the last call (JSON or RGBA bytes),
//! which it reads through [`result_ptr`] and [`result_len`] before the next
//! call. A wasm instance runs on one thread, so these live in thread-locals.

use std::cell::RefCell;

thread_local! {
    static RESULT: RefCell<Vec<u8>> = const { RefCell::new(Vec::new()) };
}

/// A zeroed block of `len` bytes that the page owns until it calls [`free`].
pub fn alloc(len: usize) -> *mut u8 {
    let mut block = vec![0u8; len].into_boxed_slice();
    let pointer = block.as_mut_ptr();
    std::mem::forget(block);
    pointer
}

/// Gives back a block from [`alloc`].
///
/// # Safety
/// `pointer` and `len` must be exactly those of one [`alloc`] call, not freed before.
pub unsafe fn free(pointer: *mut u8, len: usize) {
    if pointer.is_null() {
        return;
    }
    // SAFETY: the caller passes back what `alloc` leaked, with its length.
    drop(unsafe { Box::from_raw(std::ptr::slice_from_raw_parts_mut(pointer, len)) });
}

/// Keeps `bytes` as the answer of the current call.
pub fn set_result(bytes: Vec<u8>) {
    RESULT.with(|result| *result.borrow_mut() = bytes);
}

/// Where the last answer starts in the module's memory.
pub fn result_ptr() -> *const u8 {
    RESULT.with(|result| result.borrow().as_ptr())
}

/// The last answer's length in bytes.
pub fn result_len() -> usize {
    RESULT.with(|result| result.borrow().len())
}

/// A copy of the last answer (for native tests).
pub fn result_bytes() -> Vec<u8> {
    RESULT.with(|result| result.borrow().clone())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blocks_are_zeroed_and_given_back() {
        let pointer = alloc(16);
        // SAFETY: 16 bytes were just allocated at `pointer`.
        let block = unsafe { std::slice::from_raw_parts(pointer, 16) };
        assert!(block.iter().all(|&byte| byte == 0));
        // SAFETY: the pointer and length of that allocation.
        unsafe { free(pointer, 16) };
    }

    #[test]
    fn the_last_result_is_kept() {
        set_result(b"{}".to_vec());
        assert_eq!(result_len(), 2);
        assert_eq!(result_bytes(), b"{}");
    }
}
