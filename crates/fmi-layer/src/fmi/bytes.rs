//! A small, explicit binary format for serialized FMU states: little-endian fields, framed
//! by a magic number, a format version, the GUID and an FNV-1a 64-bit checksum, so that
//! random, truncated, oversized or foreign bytes are rejected instead of misread.

use super::error::Error;
use std::fmt;

/// Appends fields to a buffer.
#[derive(Default, Debug)]
pub struct Writer {
    pub buf: Vec<u8>,
}

impl Writer {
    pub fn f64(&mut self, v: f64) {
        self.buf.extend_from_slice(&v.to_bits().to_le_bytes());
    }
    pub fn u32(&mut self, v: u32) {
        self.buf.extend_from_slice(&v.to_le_bytes());
    }
    pub fn i32(&mut self, v: i32) {
        self.buf.extend_from_slice(&v.to_le_bytes());
    }
    pub fn bool(&mut self, v: bool) {
        self.buf.push(v as u8);
    }
    pub fn bytes(&mut self, v: &[u8]) {
        self.u32(v.len() as u32);
        self.buf.extend_from_slice(v);
    }
}

/// Reads fields back; every read fails cleanly at the end of the data.
#[derive(Debug)]
pub struct Reader<'a> {
    data: &'a [u8],
}

/// Why bytes are not a state this FMU can take. Its `Display` is the message the host's
/// logger receives.
#[derive(Clone, Debug, PartialEq)]
pub enum ReadError {
    /// The bytes do not start with this layer's magic number.
    BadMagic,
    /// The checksum does not match the bytes before it.
    Corrupt,
    /// A frame of another layout version.
    FormatVersion(u32),
    /// A state of an FMU with another GUID.
    OtherGuid,
    /// The bytes end before the state does.
    Truncated,
    /// A Boolean byte other than 0 or 1.
    BadBoolean(u8),
    /// Bytes left over after the state (how many).
    TrailingBytes(usize),
    /// A value no instance of the model takes: what it is, with the value, in words.
    Value(String),
    /// Values no run of the design reaches together: the rule broken, in words.
    Inconsistent(String),
    /// A value the model's own rules refuse (a parameter read back), with its error.
    Model(Error),
}

impl fmt::Display for ReadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        const S: &str = "serialized FMU state";
        match self {
            ReadError::BadMagic => write!(f, "bytes are not a {S} of this FMU (bad magic)"),
            ReadError::Corrupt => write!(f, "{S} is corrupt (checksum mismatch)"),
            ReadError::FormatVersion(v) => {
                write!(
                    f,
                    "{S} has format version {v}, this FMU reads {FORMAT_VERSION}"
                )
            }
            ReadError::OtherGuid => write!(f, "{S} comes from an FMU with another GUID"),
            ReadError::Truncated => write!(f, "{S} is truncated"),
            ReadError::BadBoolean(b) => write!(f, "{S} has a bad Boolean byte {b}"),
            ReadError::TrailingBytes(n) => write!(f, "{S} has {n} unexpected trailing bytes"),
            ReadError::Value(what) => write!(f, "{S} has {what}"),
            ReadError::Inconsistent(what) => write!(f, "{S} is inconsistent: {what}"),
            ReadError::Model(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for ReadError {}

impl From<Error> for ReadError {
    fn from(e: Error) -> ReadError {
        ReadError::Model(e)
    }
}

/// The layer's messages are text.
impl From<ReadError> for String {
    fn from(e: ReadError) -> String {
        e.to_string()
    }
}

impl<'a> Reader<'a> {
    pub fn new(data: &'a [u8]) -> Self {
        Reader { data }
    }
    fn take(&mut self, n: usize) -> Result<&'a [u8], ReadError> {
        if self.data.len() < n {
            return Err(ReadError::Truncated);
        }
        let (head, tail) = self.data.split_at(n);
        self.data = tail;
        Ok(head)
    }
    fn array<const N: usize>(&mut self) -> Result<[u8; N], ReadError> {
        let (head, tail) = self
            .data
            .split_first_chunk::<N>()
            .ok_or(ReadError::Truncated)?;
        self.data = tail;
        Ok(*head)
    }
    pub fn f64(&mut self) -> Result<f64, ReadError> {
        Ok(f64::from_le_bytes(self.array()?))
    }
    pub fn u32(&mut self) -> Result<u32, ReadError> {
        Ok(u32::from_le_bytes(self.array()?))
    }
    pub fn i32(&mut self) -> Result<i32, ReadError> {
        Ok(i32::from_le_bytes(self.array()?))
    }
    pub fn bool(&mut self) -> Result<bool, ReadError> {
        match self.take(1)?[0] {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(ReadError::BadBoolean(b)),
        }
    }
    pub fn bytes(&mut self) -> Result<&'a [u8], ReadError> {
        let n = self.u32()? as usize;
        self.take(n)
    }
    /// Fails unless every byte was read.
    pub fn finish(&self) -> Result<(), ReadError> {
        if self.data.is_empty() {
            Ok(())
        } else {
            Err(ReadError::TrailingBytes(self.data.len()))
        }
    }
}

/// FNV-1a, 64 bit.
pub fn fnv1a64(data: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in data {
        h ^= *b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// The frame's magic number.
pub const MAGIC: &[u8; 8] = b"FMI2STAT";
/// Version of the frame and payload layout; bump on any change.
pub const FORMAT_VERSION: u32 = 5;

/// Frames `payload`: magic, version, GUID, payload, checksum of everything before it.
pub fn frame(guid: &str, payload: &[u8]) -> Vec<u8> {
    let mut w = Writer::default();
    w.buf.extend_from_slice(MAGIC);
    w.u32(FORMAT_VERSION);
    w.bytes(guid.as_bytes());
    w.bytes(payload);
    let sum = fnv1a64(&w.buf);
    w.buf.extend_from_slice(&sum.to_le_bytes());
    w.buf
}

/// Checks a frame and returns its payload.
pub fn unframe<'a>(guid: &str, data: &'a [u8]) -> Result<&'a [u8], ReadError> {
    if data.len() < MAGIC.len() + 8 || &data[..MAGIC.len()] != MAGIC {
        return Err(ReadError::BadMagic);
    }
    let (body, sum) = data.split_at(data.len() - 8);
    if fnv1a64(body).to_le_bytes() != sum {
        return Err(ReadError::Corrupt);
    }
    let mut r = Reader::new(&body[MAGIC.len()..]);
    let version = r.u32()?;
    if version != FORMAT_VERSION {
        return Err(ReadError::FormatVersion(version));
    }
    let g = r.bytes()?;
    if g != guid.as_bytes() {
        return Err(ReadError::OtherGuid);
    }
    let payload = r.bytes()?;
    r.finish()?;
    Ok(payload)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shortest_frame_with_a_good_checksum_is_read_as_truncated() {
        // the magic and the checksum of the magic, nothing between: the frame check passes,
        // the reader finds no version
        let mut data = MAGIC.to_vec();
        data.extend_from_slice(&fnv1a64(MAGIC).to_le_bytes());
        assert_eq!(unframe("g", &data).unwrap_err(), ReadError::Truncated);
        assert_eq!(unframe("g", &data[..15]).unwrap_err(), ReadError::BadMagic);
    }

    #[test]
    fn frames_round_trip_and_reject_damage() {
        let f = frame("{g}", b"hello");
        assert_eq!(unframe("{g}", &f).unwrap(), b"hello");
        assert_eq!(unframe("{other}", &f).unwrap_err(), ReadError::OtherGuid);
        for i in 0..f.len() {
            let mut d = f.clone();
            d[i] ^= 0x40;
            assert!(unframe("{g}", &d).is_err(), "flip at {i} accepted");
        }
        for n in 0..f.len() {
            assert!(unframe("{g}", &f[..n]).is_err());
        }
        let mut long = f.clone();
        long.push(0);
        assert!(unframe("{g}", &long).is_err());
    }

    #[test]
    fn reader_stops_at_the_end() {
        let mut w = Writer::default();
        w.f64(1.5);
        w.bool(true);
        let mut r = Reader::new(&w.buf);
        assert_eq!(r.f64().unwrap(), 1.5);
        assert!(r.bool().unwrap());
        assert!(r.u32().is_err());
    }
}
