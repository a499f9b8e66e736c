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

static KEY: Local<Message> = Local::new(Message {
    bytes: [0; MESSAGE_BYTES],
    len: 0,
});

/// Replaces the message with `error`'s `Display` text, about no key.
pub fn set(error: impl Display) {
    set_at(error, "", None);
}

/// Replaces the message with `error`'s text and the key with `key`
/// (`intruders[i].key` for an intruder key).
pub fn set_at(error: impl Display, key: &str, intruder: Option<usize>) {
    MESSAGE.with(|m| {
        m.len = 0;
        let _ = write!(m, "{error}");
    });
    KEY.with(|k| {
        k.len = 0;
        let _ = match intruder {
            Some(i) => write!(k, "intruders[{i}].{key}"),
            None => write!(k, "{key}"),
        };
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

/// Address of the last error's key (UTF-8; empty when it names none).
#[unsafe(no_mangle)]
pub extern "C" fn swirl_error_key_ptr() -> u32 {
    KEY.as_ptr() as u32
}

/// Length in bytes of the last error's key.
#[unsafe(no_mangle)]
pub extern "C" fn swirl_error_key_len() -> u32 {
    KEY.with(|m| m.len as u32).unwrap_or(0)
}
