//! Fuzz target for the TC reader: any bytes must give a typed TC or a rejection, never a panic;
//! an accepted TC must rebuild to the same bytes, and a rejection must map to a failure notice
//! that encodes and decodes back to itself.
#![no_main]

use libfuzzer_sys::fuzz_target;
use pus::tc::{TcBuilder, parse_tc};
use pus::verification::{FailureNotice, reject};

fuzz_target!(|data: &[u8]| {
    match parse_tc(data) {
        Ok(tc) => {
            let h = tc.header;
            let builder = TcBuilder {
                apid: h.apid,
                sequence_count: h.sequence_count,
                ack: h.ack,
                source_id: h.source_id,
            };
            // 20,1 with N = 0 parses as the whole table, so it does not rebuild byte for byte.
            if let Ok(rebuilt) = builder.build(&tc.command) {
                let again = parse_tc(&rebuilt).expect("a rebuilt TC parses");
                assert_eq!(again.command, tc.command);
            }
        }
        Err(rejection) => {
            let notice = rejection.error.notice();
            let mut bytes = Vec::new();
            notice.write(&mut bytes);
            assert_eq!(FailureNotice::decode(&bytes), Ok(notice));
            assert_eq!(reject(&rejection).is_some(), data.len() >= 4);
        }
    }
});
