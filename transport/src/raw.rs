//! Raw CCSDS stream codec for the optional ground port: space packets back to back, no framing.
//!
//! This is what ground tools such as Yamcs (`TcpTmDataLink`) and tmtccmd (`TcpSpacepacketsClient`)
//! speak. The packet length comes from the CCSDS primary header (CCSDS 133.0-B-2 section 4.1.3:
//! packet data length = octets in the data field minus one, so a packet is `7 + data length` bytes
//! long). There is no resynchronisation: a packet whose version number is not 0 or whose length is
//! over the limit closes the connection, as a framing error does on a SpaceWire link.

use bytes::{BufMut, Bytes, BytesMut};
use tokio_util::codec::{Decoder, Encoder};

/// Length of the CCSDS primary header.
pub const PRIMARY_HEADER_LEN: usize = 6;
/// Largest CCSDS space packet (6-byte header plus 65 536 data octets).
pub const MAX_SPACE_PACKET_LEN: usize = PRIMARY_HEADER_LEN + 65_536;

/// A stream that cannot be split into space packets any more.
#[derive(Debug, thiserror::Error)]
pub enum RawStreamError {
    #[error("packet version number {0} (0 expected)")]
    Version(u8),
    #[error("space packet of {len} bytes exceeds the maximum of {max} bytes")]
    TooLong { len: usize, max: usize },
    #[error("stream closed with {0} bytes of an unfinished space packet")]
    Truncated(usize),
    #[error("i/o error: {0}")]
    Io(#[from] std::io::Error),
}

/// Total length of the space packet whose primary header starts `header`.
pub fn space_packet_len(header: &[u8; PRIMARY_HEADER_LEN]) -> usize {
    PRIMARY_HEADER_LEN + 1 + usize::from(u16::from_be_bytes([header[4], header[5]]))
}

/// Splits a byte stream into CCSDS space packets; encodes packets by writing them as they are.
#[derive(Debug, Clone)]
pub struct CcsdsStreamCodec {
    max_packet_len: usize,
}

impl CcsdsStreamCodec {
    /// A codec refusing space packets longer than `max_packet_len` bytes.
    pub fn new(max_packet_len: usize) -> Self {
        Self { max_packet_len }
    }
}

impl Default for CcsdsStreamCodec {
    fn default() -> Self {
        Self::new(MAX_SPACE_PACKET_LEN)
    }
}

impl Decoder for CcsdsStreamCodec {
    type Item = Bytes;
    type Error = RawStreamError;

    fn decode(&mut self, src: &mut BytesMut) -> Result<Option<Bytes>, RawStreamError> {
        let Some(header) = src.first_chunk::<PRIMARY_HEADER_LEN>() else {
            return Ok(None);
        };
        let version = header[0] >> 5;
        if version != 0 {
            return Err(RawStreamError::Version(version));
        }
        let len = space_packet_len(header);
        if len > self.max_packet_len {
            return Err(RawStreamError::TooLong {
                len,
                max: self.max_packet_len,
            });
        }
        if src.len() < len {
            src.reserve(len - src.len());
            return Ok(None);
        }
        Ok(Some(src.split_to(len).freeze()))
    }

    fn decode_eof(&mut self, src: &mut BytesMut) -> Result<Option<Bytes>, RawStreamError> {
        match self.decode(src)? {
            Some(packet) => Ok(Some(packet)),
            None if src.is_empty() => Ok(None),
            None => {
                let buffered = src.len();
                src.clear();
                Err(RawStreamError::Truncated(buffered))
            }
        }
    }
}

impl Encoder<Bytes> for CcsdsStreamCodec {
    type Error = RawStreamError;

    fn encode(&mut self, packet: Bytes, dst: &mut BytesMut) -> Result<(), RawStreamError> {
        dst.put_slice(&packet);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A TC[17,1] to APID 0x065, 13 bytes, ending in its CRC-16/CCITT-FALSE (0xF03F, checked by
    /// [`ping_ends_in_its_crc`]); the codec splits on the primary header's length and does not
    /// check it.
    const PING: [u8; 13] = [
        0x18, 0x65, 0xC0, 0x00, 0x00, 0x06, 0x2F, 0x11, 0x01, 0x00, 0x00, 0xF0, 0x3F,
    ];

    /// CRC-16/CCITT-FALSE bit by bit (poly 0x1021, init 0xFFFF, no reflection), as the ICD
    /// defines it (docs/icd.md section 2): written here so the check shares no code with `pus`.
    fn crc16_ccitt_false(bytes: &[u8]) -> u16 {
        let mut crc = 0xFFFF_u16;
        for &byte in bytes {
            crc ^= u16::from(byte) << 8;
            for _ in 0..8 {
                crc = if crc & 0x8000 != 0 {
                    (crc << 1) ^ 0x1021
                } else {
                    crc << 1
                };
            }
        }
        crc
    }

    #[test]
    fn ping_ends_in_its_crc() {
        // The catalogue check value of CRC-16/CCITT-FALSE.
        assert_eq!(crc16_ccitt_false(b"123456789"), 0x29B1);
        let (body, crc) = PING.split_at(PING.len() - 2);
        assert_eq!(crc16_ccitt_false(body), 0xF03F);
        assert_eq!(crc, 0xF03F_u16.to_be_bytes());
        // The length field: 13 octets = 7 + 6, the data field's length minus one.
        assert_eq!(space_packet_len(&PING[..6].try_into().unwrap()), PING.len());
    }

    #[test]
    fn splits_back_to_back_packets() {
        let mut src = BytesMut::new();
        src.put_slice(&PING);
        src.put_slice(&PING);
        src.put_slice(&PING[..5]);
        let mut codec = CcsdsStreamCodec::default();
        assert_eq!(&codec.decode(&mut src).unwrap().unwrap()[..], &PING);
        assert_eq!(&codec.decode(&mut src).unwrap().unwrap()[..], &PING);
        assert!(codec.decode(&mut src).unwrap().is_none());
        assert!(matches!(
            codec.decode_eof(&mut src),
            Err(RawStreamError::Truncated(5))
        ));
    }

    #[test]
    fn length_comes_from_the_primary_header() {
        assert_eq!(space_packet_len(&[0, 0, 0, 0, 0x00, 0x00]), 7);
        assert_eq!(space_packet_len(&[0, 0, 0, 0, 0xFF, 0xFF]), 65_542);
    }

    #[test]
    fn bad_version_and_over_long_packets_are_refused() {
        let mut src = BytesMut::from(&[0x20, 0, 0, 0, 0, 0][..]);
        assert!(matches!(
            CcsdsStreamCodec::default().decode(&mut src),
            Err(RawStreamError::Version(1))
        ));
        let mut src = BytesMut::from(&[0x08, 0x65, 0, 0, 0x00, 0x10][..]);
        assert!(matches!(
            CcsdsStreamCodec::new(16).decode(&mut src),
            Err(RawStreamError::TooLong { len: 23, max: 16 })
        ));
    }
}
