//! The last error's one-line message, as UTF-8 in linear memory.

use crate::local::Local;
use core::fmt::{self, Display, Write};

/// Bytes kept of a message; the kernel's are well under 200.
pub const MESSAGE_BYTES: usize = 256;

/// A message buffer that truncates at a character boundary (`bytes` first:
/// its address is the struct's).
#[repr(C)]
pub struct Message {
    bytes: [u8; MESSAGE_BYTES],
    len: usize,
}

impl Write for Message {
    fn write_str(&mut self, s: &str) -> fmt::Result {
        let room = MESSAGE_BYTES - self.len;
        let mut take = s.len().min(room);
        while !s.is_char_boundary(take) {
            take -= 1;
        }
        if let (Some(dst), Some(src)) = (
            self.bytes.get_mut(self.len..self.len + take),
            s.as_bytes().get(..take),
        ) {
            dst.copy_from_slice(src);
            self.len += take;
        }
        Ok(())
    }
}

static MESSAGE: Local<Message> = Local::new(Message {
    bytes: [0; MESSAGE_BYTES],
    len: 0,
});

/// Replaces the message with `error`'s `Display` text.
pub fn set(error: impl Display) {
    MESSAGE.with(|m| {
        m.len = 0;
        let _ = write!(m, "{error}");
    });
}

/// Address of the message bytes.
#[unsafe(no_mangle)]
pub extern "C" fn swirl_message_ptr() -> u32 {
    MESSAGE.as_ptr() as u32
}

/// Length in bytes of the message.
#[unsafe(no_mangle)]
pub extern "C" fn swirl_message_len() -> u32 {
    MESSAGE.with(|m| m.len as u32).unwrap_or(0)
}
