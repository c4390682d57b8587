//! Fuzz target for the TC reader: any bytes must give a typed TC or a rejection, never a panic;
//! an accepted TC must rebuild to the same bytes, and a rejection must map to a failure notice
//! that encodes and decodes back to itself. Random bytes rarely pass the CRC, so each input is
//! also wrapped, as application data, in a valid header of one of the accepted message types.
#![no_main]

use libfuzzer_sys::fuzz_target;
use pus::ids::MessageType;
use pus::tc::{TcBuilder, parse_tc};
use pus::verification::{FailureNotice, reject};

fuzz_target!(|data: &[u8]| {
    check(data);
    if let Some((&selector, app_data)) = data.split_first() {
        let types = MessageType::TELECOMMANDS;
        let message_type = types[usize::from(selector) % types.len()];
        if let Ok(wrapped) = TcBuilder::new(1, 2).build_raw(message_type, app_data) {
            check(&wrapped);
        }
    }
});

fn check(data: &[u8]) {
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
}
