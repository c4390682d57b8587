//! Benchmarks: decode plus verify (CRC, header, typed application data) of a maximum-size TC, and
//! reassembly of a 1020 x 1020 8-bit image from 16 parts (reassembler alone, and with every part
//! parsed from its raw TC bytes first).

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;

use pus::ids::MessageType;
use pus::image_record::{ImageRecordHeader, PixelFormat, split_into_parts};
use pus::reassembly::{PartOutcome, Reassembler, ReassemblyConfig};
use pus::tc::{MAX_TC_APP_DATA_LEN, TcBuilder, Telecommand, parse_tc};
use pus::time::CucTime;

fn max_size_tc(c: &mut Criterion) {
    let mut app = vec![0u8, 7, 0, 2];
    app.extend((0..MAX_TC_APP_DATA_LEN - 4).map(|i| i as u8));
    let bytes = TcBuilder::new(1, 1)
        .build_raw(MessageType::LARGE_UPLINK_INTERMEDIATE, &app)
        .expect("max-size TC");
    let mut g = c.benchmark_group("tc");
    g.throughput(Throughput::Bytes(bytes.len() as u64));
    g.bench_function("parse_max_size_65542", |b| {
        b.iter(|| parse_tc(black_box(&bytes)).expect("valid"))
    });
    g.finish();
}

fn image_parts() -> (Vec<Telecommand>, Vec<Vec<u8>>) {
    let header = ImageRecordHeader {
        format: PixelFormat::Gray8,
        width: 1020,
        height: 1020,
        acquisition_time: CucTime::new(1, 0),
    };
    let mut record = header.to_bytes().to_vec();
    record.extend((0..1020 * 1020).map(|i| (i % 253) as u8));
    let parts = split_into_parts(5, &record, 65_280).expect("parts");
    assert_eq!(parts.len(), 16);
    let raw = parts
        .iter()
        .enumerate()
        .map(|(i, p)| TcBuilder::new(i as u16, 1).build(p).expect("TC"))
        .collect();
    (parts, raw)
}

fn feed(r: &mut Reassembler, p: &Telecommand) -> Option<PartOutcome> {
    match p {
        Telecommand::LargeUplinkPart {
            kind,
            transaction_id,
            part_seq,
            data,
        } => r.on_part(0, *kind, *transaction_id, *part_seq, data).ok(),
        _ => None,
    }
}

fn reassembly(c: &mut Criterion) {
    let (parts, raw) = image_parts();
    let mut g = c.benchmark_group("reassembly");
    g.throughput(Throughput::Bytes(1_040_412));
    g.bench_function("1020x1020_gray8_16_parts", |b| {
        b.iter(|| {
            let mut r = Reassembler::new(ReassemblyConfig::default());
            let last = parts.iter().map(|p| feed(&mut r, p)).last().flatten();
            assert!(matches!(last, Some(PartOutcome::Complete { .. })));
            last
        })
    });
    g.bench_function("1020x1020_gray8_16_parts_from_raw_tcs", |b| {
        b.iter(|| {
            let mut r = Reassembler::new(ReassemblyConfig::default());
            let last = raw
                .iter()
                .map(|bytes| feed(&mut r, &parse_tc(black_box(bytes)).expect("TC").command))
                .last()
                .flatten();
            assert!(matches!(last, Some(PartOutcome::Complete { .. })));
            last
        })
    });
    g.finish();
}

criterion_group!(benches, max_size_tc, reassembly);
criterion_main!(benches);
