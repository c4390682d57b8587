//! ECSS-E-ST-50-53C CCSDS packet transfer protocol: the 4-byte header in front of a space packet.
//!
//! SpaceWire packet = `target logical address (1) | protocol ID = 0x02 (1) | reserved = 0x00 (1) |
//! user application = 0x00 (1) | CCSDS space packet` (ECSS-E-ST-50-53C clause 5.2; IPU ICD
//! section 1). Leading path addresses are stripped by routers before the packet reaches an end
//! node, so the first byte received is the target logical address.
//!
//! On receipt the target address and the protocol ID must match, and the reserved byte must be zero;
//! anything else is a [`PtpError`] and the packet is discarded (and counted) by the link. The user
//! application byte is left to the user application by the standard; the IPU writes 0x00 and does not
//! check it on receipt.

use bytes::{BufMut, Bytes, BytesMut};

/// Length of the packet-transfer header.
pub const HEADER_LEN: usize = 4;
/// Protocol identifier of the CCSDS packet transfer protocol.
pub const PROTOCOL_ID_CCSDS: u8 = 0x02;
/// Default logical address of an end node (ECSS-E-ST-50-51C), the ICD default for IPU and OBC.
pub const DEFAULT_LOGICAL_ADDRESS: u8 = 0xFE;
/// User application byte written by the IPU.
pub const USER_APPLICATION: u8 = 0x00;

/// Why a received SpaceWire packet is not a CCSDS packet for this node.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum PtpError {
    #[error("packet of {0} bytes is shorter than the 4-byte packet-transfer header")]
    TooShort(usize),
    #[error("target logical address 0x{found:02X}, this node is 0x{expected:02X}")]
    WrongAddress { found: u8, expected: u8 },
    #[error("protocol ID 0x{0:02X}, only 0x02 (CCSDS packet transfer) is served")]
    WrongProtocol(u8),
    #[error("non-zero reserved byte 0x{0:02X} in the packet-transfer header")]
    ReservedNotZero(u8),
}

/// Appends a SpaceWire packet carrying `space_packet` to `target_address` to `dst`.
pub fn wrap_into(target_address: u8, space_packet: &[u8], dst: &mut BytesMut) {
    dst.reserve(HEADER_LEN + space_packet.len());
    dst.put_slice(&[target_address, PROTOCOL_ID_CCSDS, 0x00, USER_APPLICATION]);
    dst.put_slice(space_packet);
}

/// A new SpaceWire packet carrying `space_packet` to `target_address`.
pub fn wrap(target_address: u8, space_packet: &[u8]) -> Bytes {
    let mut dst = BytesMut::with_capacity(HEADER_LEN + space_packet.len());
    wrap_into(target_address, space_packet, &mut dst);
    dst.freeze()
}

/// Checks the header of a received SpaceWire packet for this node (`own_address`) and returns the
/// CCSDS space packet it carries, without copying.
pub fn unwrap(spw_packet: Bytes, own_address: u8) -> Result<Bytes, PtpError> {
    check_header(&spw_packet, own_address)?;
    Ok(spw_packet.slice(HEADER_LEN..))
}

/// Checks the header of a received SpaceWire packet for this node.
pub fn check_header(spw_packet: &[u8], own_address: u8) -> Result<(), PtpError> {
    let [address, protocol, reserved, _user_application, ..] = *spw_packet else {
        return Err(PtpError::TooShort(spw_packet.len()));
    };
    if address != own_address {
        return Err(PtpError::WrongAddress {
            found: address,
            expected: own_address,
        });
    }
    if protocol != PROTOCOL_ID_CCSDS {
        return Err(PtpError::WrongProtocol(protocol));
    }
    if reserved != 0 {
        return Err(PtpError::ReservedNotZero(reserved));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_writes_the_50_53c_header() {
        let packet = wrap(0xFE, &[0x18, 0x65]);
        assert_eq!(&packet[..], &[0xFE, 0x02, 0x00, 0x00, 0x18, 0x65]);
        let packet = wrap(0x43, &[]);
        assert_eq!(&packet[..], &[0x43, 0x02, 0x00, 0x00]);
    }

    #[test]
    fn unwrap_returns_the_space_packet() {
        let raw = Bytes::from_static(&[0xFE, 0x02, 0x00, 0x00, 1, 2, 3]);
        assert_eq!(&unwrap(raw, 0xFE).unwrap()[..], &[1, 2, 3]);
        // The user application byte is not checked.
        let raw = Bytes::from_static(&[0xFE, 0x02, 0x00, 0x7F, 9]);
        assert_eq!(&unwrap(raw, 0xFE).unwrap()[..], &[9]);
    }

    #[test]
    fn wrong_address_protocol_reserved_and_short_packets_are_refused() {
        let cases: [(&[u8], PtpError); 6] = [
            (
                &[0xFD, 0x02, 0, 0, 1],
                PtpError::WrongAddress {
                    found: 0xFD,
                    expected: 0xFE,
                },
            ),
            (&[0xFE, 0x01, 0, 0, 1], PtpError::WrongProtocol(0x01)),
            (&[0xFE, 0x00, 0, 0, 1], PtpError::WrongProtocol(0x00)),
            (&[0xFE, 0x02, 0x10, 0, 1], PtpError::ReservedNotZero(0x10)),
            (&[0xFE, 0x02, 0], PtpError::TooShort(3)),
            (&[], PtpError::TooShort(0)),
        ];
        for (raw, expected) in cases {
            assert_eq!(unwrap(Bytes::copy_from_slice(raw), 0xFE), Err(expected));
        }
    }

    #[test]
    fn own_address_is_configurable() {
        let raw = wrap(0x20, &[5]);
        assert_eq!(&unwrap(raw.clone(), 0x20).unwrap()[..], &[5]);
        assert!(unwrap(raw, 0xFE).is_err());
    }
}
