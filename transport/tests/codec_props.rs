//! Property tests of the codecs: arbitrary bytes never panic them, encode/decode round-trips under
//! any fragmentation and any TCP segmentation, and the streaming decoder agrees with a naive
//! whole-buffer reference parser written from the ICD text.

use bytes::{BufMut, Bytes, BytesMut};
use proptest::prelude::*;
use tokio_util::codec::{Decoder, Encoder};
use transport::frame::{self, Frame, SsdtpCodec};
use transport::ptp;
use transport::raw::CcsdsStreamCodec;

/// Outcome of decoding a whole stream: the frames, then how it ended.
#[derive(Debug, PartialEq, Eq)]
enum End {
    Clean,
    Truncated,
    Error,
}

/// Feeds `wire` to the streaming decoder in chunks of the given sizes (cycled), then ends the stream.
fn stream_decode(max: usize, wire: &[u8], chunks: &[usize]) -> (Vec<Frame>, End) {
    let mut codec = SsdtpCodec::new(max);
    let mut src = BytesMut::new();
    let mut frames = Vec::new();
    let mut offset = 0;
    let mut sizes = chunks.iter().cycle();
    while offset < wire.len() {
        let size = (*sizes.next().unwrap_or(&wire.len())).clamp(1, wire.len() - offset);
        src.put_slice(&wire[offset..offset + size]);
        offset += size;
        loop {
            match codec.decode(&mut src) {
                Ok(Some(frame)) => frames.push(frame),
                Ok(None) => break,
                Err(_) => return (frames, End::Error),
            }
        }
    }
    match codec.decode_eof(&mut src) {
        Ok(Some(frame)) => {
            frames.push(frame);
            (frames, End::Clean)
        }
        Ok(None) => (frames, End::Clean),
        Err(frame::FrameError::Truncated { .. }) => (frames, End::Truncated),
        Err(_) => (frames, End::Error),
    }
}

/// Naive reference: the ICD rules applied to a complete buffer, frame by frame.
fn reference_decode(max: usize, wire: &[u8]) -> (Vec<Frame>, End) {
    let mut frames = Vec::new();
    let mut packet: Vec<u8> = Vec::new();
    let mut in_packet = false;
    let mut rest = wire;
    loop {
        if rest.is_empty() {
            let end = if in_packet {
                End::Truncated
            } else {
                End::Clean
            };
            return (frames, end);
        }
        if rest.len() < 12 {
            return (frames, End::Truncated);
        }
        let (flag, reserved) = (rest[0], rest[1]);
        let length = rest[2..12]
            .iter()
            .fold(0u128, |acc, byte| acc * 256 + u128::from(*byte));
        if reserved != 0 {
            return (frames, End::Error);
        }
        let is_data = matches!(flag, 0x00..=0x02);
        if is_data && length + packet.len() as u128 > max as u128 {
            return (frames, End::Error);
        }
        if !(is_data || (flag == 0x30 && length == 2)) {
            return (frames, End::Error);
        }
        let length = length as usize;
        if rest.len() < 12 + length {
            return (frames, End::Truncated);
        }
        let payload = &rest[12..12 + length];
        rest = &rest[12 + length..];
        match flag {
            0x30 => frames.push(Frame::TimeCode {
                code: payload[0],
                reserved: payload[1],
            }),
            0x02 => {
                packet.extend_from_slice(payload);
                in_packet = true;
            }
            _ => {
                packet.extend_from_slice(payload);
                let whole = Bytes::from(std::mem::take(&mut packet));
                in_packet = false;
                frames.push(if flag == 0x00 {
                    Frame::Packet(whole)
                } else {
                    Frame::ErrorEnd(whole)
                });
            }
        }
    }
}

/// One frame as written on the wire, possibly malformed.
#[derive(Debug, Clone)]
struct WireFrame {
    flag: u8,
    reserved: u8,
    payload: Vec<u8>,
}

fn wire_frame() -> impl Strategy<Value = WireFrame> {
    let flag = prop_oneof![
        8 => Just(0x00u8), 4 => Just(0x02u8), 2 => Just(0x01u8), 2 => Just(0x30u8), 1 => any::<u8>()
    ];
    let reserved = prop_oneof![20 => Just(0u8), 1 => any::<u8>()];
    let payload = prop_oneof![
        8 => proptest::collection::vec(any::<u8>(), 0..64),
        2 => Just(vec![0u8; 2]),
        1 => proptest::collection::vec(any::<u8>(), 100..400),
    ];
    (flag, reserved, payload).prop_map(|(flag, reserved, payload)| WireFrame {
        flag,
        reserved,
        payload,
    })
}

/// A valid packet-level frame, for round-trips.
fn frame_value() -> impl Strategy<Value = Frame> {
    let bytes = || proptest::collection::vec(any::<u8>(), 0..300).prop_map(Bytes::from);
    prop_oneof![
        4 => bytes().prop_map(Frame::Packet),
        1 => bytes().prop_map(Frame::ErrorEnd),
        1 => (any::<u8>(), any::<u8>()).prop_map(|(code, reserved)| Frame::TimeCode { code, reserved }),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn arbitrary_bytes_never_panic_the_decoders(
        wire in proptest::collection::vec(any::<u8>(), 0..2048),
        chunks in proptest::collection::vec(1usize..64, 1..8),
        max in 0usize..100_000,
    ) {
        let _ = stream_decode(max, &wire, &chunks);
        let mut raw = CcsdsStreamCodec::new(max);
        let mut src = BytesMut::from(&wire[..]);
        while let Ok(Some(_)) = raw.decode(&mut src) {}
        let _ = raw.decode_eof(&mut src);
        let _ = ptp::unwrap(Bytes::from(wire), 0xFE);
    }

    #[test]
    fn streaming_decoder_agrees_with_the_reference(
        frames in proptest::collection::vec(wire_frame(), 0..12),
        cut in any::<prop::sample::Index>(),
        truncate in any::<bool>(),
        chunks in proptest::collection::vec(1usize..200, 1..6),
        max in prop_oneof![Just(70_000usize), 0usize..600],
    ) {
        let mut wire = BytesMut::new();
        for f in &frames {
            frame::write_frame_header(f.flag, f.reserved, f.payload.len() as u128, &mut wire);
            wire.put_slice(&f.payload);
        }
        let len = if truncate && !wire.is_empty() { cut.index(wire.len()) } else { wire.len() };
        let wire = &wire[..len];
        prop_assert_eq!(stream_decode(max, wire, &chunks), reference_decode(max, wire));
    }

    #[test]
    fn frames_round_trip_under_any_fragmentation_and_segmentation(
        frames in proptest::collection::vec(frame_value(), 0..10),
        fragment in 1usize..100,
        fragmented in any::<bool>(),
        chunks in proptest::collection::vec(1usize..500, 1..6),
    ) {
        let mut codec = SsdtpCodec::new(1000);
        let mut wire = BytesMut::new();
        for f in &frames {
            match f {
                Frame::Packet(packet) | Frame::ErrorEnd(packet) if fragmented => {
                    let last_flag = if matches!(f, Frame::Packet(_)) { 0x00 } else { 0x01 };
                    let pieces: Vec<&[u8]> = packet.chunks(fragment).collect();
                    let (last, head) = pieces.split_last().map_or((&[][..], &[][..]), |(l, h)| (*l, h));
                    for piece in head {
                        frame::write_frame(frame::FLAG_FRAGMENT, piece, &mut wire);
                    }
                    frame::write_frame(last_flag, last, &mut wire);
                }
                other => codec.encode(other.clone(), &mut wire).unwrap(),
            }
        }
        let (decoded, end) = stream_decode(1000, &wire, &chunks);
        prop_assert_eq!(end, End::Clean);
        prop_assert_eq!(decoded, frames);
    }

    #[test]
    fn ptp_wrap_unwrap_round_trips(
        packet in proptest::collection::vec(any::<u8>(), 0..200),
        address in any::<u8>(),
    ) {
        let wrapped = ptp::wrap(address, &packet);
        prop_assert_eq!(wrapped.len(), packet.len() + 4);
        prop_assert_eq!(&ptp::unwrap(wrapped.clone(), address).unwrap()[..], &packet[..]);
        let other = address.wrapping_add(1);
        prop_assert!(ptp::unwrap(wrapped, other).is_err());
    }

    #[test]
    fn raw_stream_splits_back_to_back_packets(
        packets in proptest::collection::vec(proptest::collection::vec(any::<u8>(), 1..300), 0..10),
        chunks in proptest::collection::vec(1usize..100, 1..6),
    ) {
        // Give each packet a valid primary header whose length field matches its data field.
        let packets: Vec<Bytes> = packets.into_iter().map(|data| {
            let mut p = BytesMut::new();
            p.put_slice(&[0x08, 0x65, 0xC0, 0x00]);
            p.put_u16((data.len() - 1) as u16);
            p.put_slice(&data);
            p.freeze()
        }).collect();
        let wire: Vec<u8> = packets.iter().flat_map(|p| p.iter().copied()).collect();
        let mut codec = CcsdsStreamCodec::default();
        let mut src = BytesMut::new();
        let mut out = Vec::new();
        let mut offset = 0;
        for size in chunks.iter().cycle() {
            if offset >= wire.len() { break; }
            let size = (*size).min(wire.len() - offset);
            src.put_slice(&wire[offset..offset + size]);
            offset += size;
            while let Some(packet) = codec.decode(&mut src).unwrap() {
                out.push(packet);
            }
        }
        prop_assert!(codec.decode_eof(&mut src).unwrap().is_none());
        prop_assert_eq!(out, packets);
    }
}
