//! The byte format of a serialized FMU state (fmi2SerializeFMUstate).
//!
//! ```text
//! magic "ROBOFMU\0" | format version u32 | GUID length u32 | GUID bytes | machine state u8 |
//! payload length u32 | payload (postcard of UnitState) | CRC-32 of all preceding bytes u32
//! ```
//! All integers little-endian. The GUID ties a state to one model and one interface; the CRC
//! catches truncation and bit flips before anything is decoded.

use super::machine::Machine;
use crate::cosim::UnitState;

/// A stored FMU state (fmi2GetFMUstate): the unit's state plus the machine state.
pub struct SavedState {
    magic: u64,
    pub guid: String,
    pub machine: Machine,
    pub unit: UnitState,
}

const STATE_MAGIC: u64 = 0x726f_626f_7374_6174; // "robostat"

impl SavedState {
    pub fn new(guid: &str, machine: Machine, unit: UnitState) -> Self {
        SavedState {
            magic: STATE_MAGIC,
            guid: guid.to_string(),
            machine,
            unit,
        }
    }
    pub fn is_valid(&self) -> bool {
        self.magic == STATE_MAGIC
    }
    pub fn invalidate(&mut self) {
        self.magic = 0;
    }
}

const MAGIC: &[u8; 8] = b"ROBOFMU\0";
pub const FORMAT_VERSION: u32 = 2;

pub fn encode(s: &SavedState) -> Vec<u8> {
    let payload = postcard::to_stdvec(&s.unit).unwrap_or_default();
    let mut out = Vec::with_capacity(32 + s.guid.len() + payload.len());
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&(s.guid.len() as u32).to_le_bytes());
    out.extend_from_slice(s.guid.as_bytes());
    out.push(s.machine as u8);
    out.extend_from_slice(&(payload.len() as u32).to_le_bytes());
    out.extend_from_slice(&payload);
    let crc = crc32fast::hash(&out);
    out.extend_from_slice(&crc.to_le_bytes());
    out
}

struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8], String> {
        let end = self.at.checked_add(n).filter(|&e| e <= self.bytes.len());
        match end {
            Some(e) => {
                let s = &self.bytes[self.at..e];
                self.at = e;
                Ok(s)
            }
            None => Err(format!(
                "serialized FMU state is truncated: {what} needs {n} bytes at offset {}, {} bytes in all",
                self.at,
                self.bytes.len()
            )),
        }
    }
    fn u32(&mut self, what: &str) -> Result<u32, String> {
        let b = self.take(4, what)?;
        Ok(u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
    }
}

pub fn decode(bytes: &[u8]) -> Result<SavedState, String> {
    if bytes.len() < MAGIC.len() || &bytes[..MAGIC.len()] != MAGIC {
        return Err("not a robofmu FMU state (wrong magic bytes)".into());
    }
    if bytes.len() < MAGIC.len() + 8 {
        return Err(format!(
            "serialized FMU state is truncated ({} bytes)",
            bytes.len()
        ));
    }
    let (body, crc) = bytes.split_at(bytes.len() - 4);
    let mut r = Reader {
        bytes: body,
        at: MAGIC.len(),
    };
    let version = r.u32("format version")?;
    if version != FORMAT_VERSION {
        return Err(format!(
            "serialized FMU state has format version {version}; this FMU reads version {FORMAT_VERSION}"
        ));
    }
    let stored = u32::from_le_bytes([crc[0], crc[1], crc[2], crc[3]]);
    if crc32fast::hash(body) != stored {
        return Err("serialized FMU state is corrupt (checksum mismatch)".into());
    }
    let glen = r.u32("GUID length")? as usize;
    let guid = std::str::from_utf8(r.take(glen, "GUID")?)
        .map_err(|_| "serialized FMU state: GUID is not UTF-8".to_string())?
        .to_string();
    let m = r.take(1, "machine state")?[0];
    let machine = Machine::from_u8(m)
        .ok_or_else(|| format!("serialized FMU state: bad machine state {m}"))?;
    let plen = r.u32("payload length")? as usize;
    let payload = r.take(plen, "payload")?;
    if r.at != body.len() {
        return Err("serialized FMU state has trailing bytes".into());
    }
    let unit: UnitState = postcard::from_bytes(payload)
        .map_err(|e| format!("serialized FMU state payload does not decode: {e}"))?;
    Ok(SavedState::new(&guid, machine, unit))
}
