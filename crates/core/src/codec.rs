//! The one byte codec of the crate: little-endian numbers, booleans as one
//! byte 0/1, and every length (of a sequence, a text, a nested block) as a
//! u64. The simulation snapshot and the FMU state (docs/fmi.md) are both
//! written and read through it.

use crate::machine::Value;
use std::fmt;

/// Why bytes could not be read.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum CodecError {
    /// The bytes end before the value.
    Truncated,
    /// A value that no writer produces (named).
    Corrupted(String),
    /// Bytes are left after the last value.
    TrailingBytes,
}

impl fmt::Display for CodecError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CodecError::Truncated => write!(f, "truncated"),
            CodecError::Corrupted(what) => write!(f, "corrupted ({what})"),
            CodecError::TrailingBytes => write!(f, "followed by trailing bytes"),
        }
    }
}

impl std::error::Error for CodecError {}

#[derive(Debug, Default)]
pub struct Writer(Vec<u8>);

impl Writer {
    pub fn new() -> Writer {
        Writer(Vec::new())
    }
    pub fn with_capacity(n: usize) -> Writer {
        Writer(Vec::with_capacity(n))
    }
    pub fn into_bytes(self) -> Vec<u8> {
        self.0
    }
    /// Bytes as they are, without a length (magic numbers, digests).
    pub fn raw(&mut self, b: &[u8]) {
        self.0.extend_from_slice(b);
    }
    pub fn u8(&mut self, x: u8) {
        self.0.push(x);
    }
    pub fn u32(&mut self, x: u32) {
        self.raw(&x.to_le_bytes());
    }
    pub fn u64(&mut self, x: u64) {
        self.raw(&x.to_le_bytes());
    }
    pub fn len(&mut self, n: usize) {
        self.u64(n as u64);
    }
    pub fn f64(&mut self, x: f64) {
        self.u64(x.to_bits());
    }
    pub fn bool(&mut self, x: bool) {
        self.u8(u8::from(x));
    }
    pub fn opt_f64(&mut self, x: Option<f64>) {
        self.bool(x.is_some());
        self.f64(x.unwrap_or(0.0));
    }
    /// A parameter's or input's value: a type tag (0 Real, 1 Integer,
    /// 2 Boolean) and 8 bytes.
    pub fn value(&mut self, v: Value) {
        match v {
            Value::Real(x) => {
                self.u8(0);
                self.f64(x);
            }
            Value::Integer(i) => {
                self.u8(1);
                self.u64(i as u64);
            }
            Value::Boolean(b) => {
                self.u8(2);
                self.u64(u64::from(b));
            }
        }
    }
    /// A length, then the bytes.
    pub fn bytes(&mut self, b: &[u8]) {
        self.len(b.len());
        self.raw(b);
    }
    pub fn str(&mut self, s: &str) {
        self.bytes(s.as_bytes());
    }
    pub fn f64s(&mut self, v: &[f64]) {
        self.len(v.len());
        v.iter().for_each(|&x| self.f64(x));
    }
    pub fn bools(&mut self, v: &[bool]) {
        self.len(v.len());
        v.iter().for_each(|&x| self.bool(x));
    }
}

#[derive(Debug)]
pub struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    pub fn new(bytes: &'a [u8]) -> Reader<'a> {
        Reader { bytes, at: 0 }
    }
    pub fn remaining(&self) -> usize {
        self.bytes.len() - self.at
    }
    /// Every byte is read.
    pub fn finish(&self) -> Result<(), CodecError> {
        if self.remaining() == 0 {
            Ok(())
        } else {
            Err(CodecError::TrailingBytes)
        }
    }
    pub fn raw(&mut self, n: usize) -> Result<&'a [u8], CodecError> {
        if n > self.remaining() {
            return Err(CodecError::Truncated);
        }
        let s = &self.bytes[self.at..self.at + n];
        self.at += n;
        Ok(s)
    }
    pub fn array<const N: usize>(&mut self) -> Result<[u8; N], CodecError> {
        let mut a = [0u8; N];
        a.copy_from_slice(self.raw(N)?);
        Ok(a)
    }
    pub fn u8(&mut self) -> Result<u8, CodecError> {
        Ok(self.raw(1)?[0])
    }
    pub fn u32(&mut self) -> Result<u32, CodecError> {
        Ok(u32::from_le_bytes(self.array()?))
    }
    pub fn u64(&mut self) -> Result<u64, CodecError> {
        Ok(u64::from_le_bytes(self.array()?))
    }
    /// A length of items of at least `item` bytes each: refused when the
    /// rest of the buffer cannot hold them (so no huge allocation).
    pub fn len(&mut self, item: usize) -> Result<usize, CodecError> {
        let n = self.u64()?;
        match usize::try_from(n) {
            Ok(n) if n.saturating_mul(item.max(1)) <= self.remaining() => Ok(n),
            _ => Err(CodecError::Truncated),
        }
    }
    pub fn f64(&mut self) -> Result<f64, CodecError> {
        Ok(f64::from_bits(self.u64()?))
    }
    /// A value as [`Writer::value`] writes it.
    pub fn value(&mut self) -> Result<Value, CodecError> {
        let tag = self.u8()?;
        let raw = self.u64()?;
        match tag {
            0 => Ok(Value::Real(f64::from_bits(raw))),
            1 => Ok(Value::Integer(raw as i64)),
            2 => Ok(Value::Boolean(raw != 0)),
            t => Err(CodecError::Corrupted(format!("value tag {t}"))),
        }
    }
    pub fn bool(&mut self) -> Result<bool, CodecError> {
        match self.u8()? {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(CodecError::Corrupted(format!("boolean byte {b}"))),
        }
    }
    pub fn opt_f64(&mut self) -> Result<Option<f64>, CodecError> {
        let some = self.bool()?;
        let x = self.f64()?;
        Ok(some.then_some(x))
    }
    pub fn bytes(&mut self) -> Result<&'a [u8], CodecError> {
        let n = self.len(1)?;
        self.raw(n)
    }
    pub fn str(&mut self) -> Result<&'a str, CodecError> {
        std::str::from_utf8(self.bytes()?).map_err(|_| CodecError::Corrupted("text".into()))
    }
    pub fn f64s(&mut self) -> Result<Vec<f64>, CodecError> {
        let n = self.len(8)?;
        (0..n).map(|_| self.f64()).collect()
    }
    pub fn bools(&mut self) -> Result<Vec<bool>, CodecError> {
        let n = self.len(1)?;
        (0..n).map(|_| self.bool()).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_and_refusals() {
        let mut w = Writer::new();
        w.u32(7);
        w.f64(-0.0);
        w.opt_f64(Some(2.5));
        w.opt_f64(None);
        w.str("héllo");
        w.f64s(&[1.0, f64::NAN]);
        w.bools(&[true, false]);
        let b = w.into_bytes();
        let mut r = Reader::new(&b);
        assert_eq!(r.u32(), Ok(7));
        assert_eq!(r.f64().map(f64::to_bits), Ok((-0.0f64).to_bits()));
        assert_eq!(r.opt_f64(), Ok(Some(2.5)));
        assert_eq!(r.opt_f64(), Ok(None));
        assert_eq!(r.str(), Ok("héllo"));
        let v = r.f64s().expect("f64s");
        assert_eq!(v[0], 1.0);
        assert!(v[1].is_nan());
        assert_eq!(r.bools(), Ok(vec![true, false]));
        assert_eq!(r.finish(), Ok(()));
        // Every cut is refused, never a panic.
        for cut in 0..b.len() {
            let mut r = Reader::new(&b[..cut]);
            let all = (|| -> Result<(), CodecError> {
                r.u32()?;
                r.f64()?;
                r.opt_f64()?;
                r.opt_f64()?;
                r.str()?;
                r.f64s()?;
                r.bools()?;
                Ok(())
            })();
            assert_eq!(all, Err(CodecError::Truncated), "cut {cut}");
        }
        // A length beyond the buffer is refused before allocating.
        let mut w = Writer::new();
        w.u64(u64::MAX);
        assert_eq!(
            Reader::new(&w.into_bytes()).f64s(),
            Err(CodecError::Truncated)
        );
        assert!(matches!(
            Reader::new(&[2]).bool(),
            Err(CodecError::Corrupted(_))
        ));
    }
}
