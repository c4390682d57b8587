//! Fuzz target for the SSDTP2 frame decoder (and the raw-CCSDS stream decoder): any byte stream,
//! delivered in any segmentation, must give frames or a precise error, never a panic, and never a
//! packet over the configured limit.
#![no_main]

use bytes::{BufMut, BytesMut};
use libfuzzer_sys::fuzz_target;
use tokio_util::codec::Decoder;
use transport::frame::{Frame, SsdtpCodec};
use transport::raw::CcsdsStreamCodec;

fuzz_target!(|data: &[u8]| {
    // First byte: segment size; second: the limit, so both small and ICD-sized limits are explored.
    let [segment, limit, stream @ ..] = data else {
        return;
    };
    let segment = usize::from(*segment).max(1);
    let max = if *limit == 0 { 70_000 } else { usize::from(*limit) * 4 };

    let mut codec = SsdtpCodec::new(max);
    let mut src = BytesMut::new();
    'feed: for chunk in stream.chunks(segment) {
        src.put_slice(chunk);
        loop {
            match codec.decode(&mut src) {
                Ok(Some(Frame::Packet(p) | Frame::ErrorEnd(p))) => assert!(p.len() <= max),
                Ok(Some(Frame::TimeCode { .. })) => {}
                Ok(None) => break,
                Err(_) => break 'feed,
            }
        }
    }
    let _ = codec.decode_eof(&mut src);

    let mut raw = CcsdsStreamCodec::new(max);
    let mut src = BytesMut::from(stream);
    while let Ok(Some(packet)) = raw.decode(&mut src) {
        assert!(packet.len() <= max && packet.len() >= 7);
    }
    let _ = raw.decode_eof(&mut src);
});
