//! Throughput of the transport for one 1020 x 1020 8-bit image (1 040 400 bytes) sent as 16 CCSDS
//! packets of ~65 kB (the ST[13] part size of the protocol notes): through the frame codec alone, and
//! through a real loopback TCP link (client -> IPU for the TC direction, IPU -> client for TM).
//! Criterion's throughput is over the image bytes; Mbit/s = MiB/s x 8.389 (or GB/s x 8000).

use std::time::{Duration, Instant};

use bytes::{BufMut, Bytes, BytesMut};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use tokio_util::codec::{Decoder, Encoder};
use transport::client::{ClientConfig, SpwClient};
use transport::frame::SsdtpCodec;
use transport::{CancellationToken, LinkConfig, LinkId, Links, Route, ptp};

const IMAGE_BYTES: usize = 1020 * 1020;
const PARTS: usize = 16;
/// ST[13] part overhead: primary header 6, secondary header 5, transaction ID and part number 4, CRC 2.
const PART_OVERHEAD: usize = 17;

/// The image as 16 space packets (the last one shorter), with a valid primary-header length.
fn image_packets() -> Vec<Bytes> {
    let part = IMAGE_BYTES.div_ceil(PARTS);
    (0..PARTS)
        .map(|index| {
            let len = part.min(IMAGE_BYTES - index * part);
            let total = len + PART_OVERHEAD;
            let mut packet = BytesMut::with_capacity(total);
            packet.put_slice(&[0x18, 0x65, 0xC0, index as u8]);
            packet.put_u16((total - 7) as u16);
            packet.put_bytes((index * 37) as u8, total - 6);
            packet.freeze()
        })
        .collect()
}

fn codec(c: &mut Criterion) {
    let packets = image_packets();
    let mut group = c.benchmark_group("image_1020x1020");
    group.throughput(Throughput::Bytes(IMAGE_BYTES as u64));
    let mut codec = SsdtpCodec::default();
    let mut wire = BytesMut::with_capacity(2 * IMAGE_BYTES);
    group.bench_function("codec_encode_decode", |b| {
        b.iter(|| {
            for packet in &packets {
                let spw = ptp::wrap(0xFE, packet);
                codec.encode(&spw[..], &mut wire).expect("fits");
            }
            let mut decoded = 0;
            while let Some(frame) = codec.decode(&mut wire).expect("valid") {
                decoded += 1;
                std::hint::black_box(frame);
            }
            assert_eq!(decoded, PARTS);
        })
    });
    group.finish();
}

fn loopback(c: &mut Criterion) {
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .enable_all()
        .build()
        .expect("runtime");
    let packets = image_packets();
    let shutdown = CancellationToken::new();
    let (mut channels, mut client) = runtime.block_on(async {
        let (links, channels) = Links::bind(LinkConfig::ephemeral()).await.expect("bind");
        let addr = links.local_addrs().nominal;
        tokio::spawn(links.run(shutdown.clone()));
        let client = SpwClient::connect(addr, ClientConfig::default())
            .await
            .expect("connect");
        (channels, client)
    });

    let mut group = c.benchmark_group("image_1020x1020");
    group.throughput(Throughput::Bytes(IMAGE_BYTES as u64));
    group.bench_function("loopback_tcp_tc_in", |b| {
        b.iter_custom(|iterations| {
            runtime.block_on(async {
                let start = Instant::now();
                for _ in 0..iterations {
                    let send = async {
                        for packet in &packets {
                            client.feed_packet(packet).await.expect("send");
                        }
                        client.flush().await.expect("flush");
                    };
                    let receive = async {
                        for _ in 0..PARTS {
                            let inbound = channels.inbound.recv().await.expect("inbound");
                            std::hint::black_box(inbound);
                        }
                    };
                    tokio::join!(send, receive);
                }
                start.elapsed()
            })
        })
    });
    group.bench_function("loopback_tcp_tm_out", |b| {
        b.iter_custom(|iterations| {
            runtime.block_on(async {
                let start = Instant::now();
                for _ in 0..iterations {
                    for packet in &packets {
                        channels
                            .tm
                            .send(Route::ReplyTo(LinkId::Nominal), packet.clone())
                            .expect("queued");
                    }
                    for _ in 0..PARTS {
                        std::hint::black_box(client.recv_packet().await.expect("tm"));
                    }
                }
                start.elapsed()
            })
        })
    });
    group.finish();
    shutdown.cancel();
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(3));
    targets = codec, loopback
}
criterion_main!(benches);
