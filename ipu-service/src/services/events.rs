//! Event reporting, ST[5] (ECSS-E-ST-70-41C section 6.5; ICD section 3.8): events are unsolicited
//! TM on the active link. The services raise theirs through [`Outbox::emit`]; the link layer's
//! events become PUS events in [`on_link_event`].

use pus::events::{Event, FramingReason};
use pus::tm::{TmMessage, TmReport};
use tracing::info;
use transport::{FramingFault, LinkEvent, Route};

use super::{Outbox, pus_link};

impl Outbox {
    /// Sends `event` as unsolicited TM (5,1..5,4 by its severity).
    pub(crate) fn emit(&mut self, event: Event) {
        self.send(
            Route::Unsolicited,
            TmMessage::unsolicited(TmReport::Event(event)),
        );
    }
}

/// Raises the PUS event of a link-layer event, for those the ICD has one for.
pub(crate) fn on_link_event(out: &mut Outbox, event: LinkEvent) {
    log_link_event(&event);
    let pus_event = match event {
        LinkEvent::Up { link, .. } => pus_link(link).map(|link| Event::LinkUp { link }),
        LinkEvent::Down { link, .. } => pus_link(link).map(|link| Event::LinkDown { link }),
        LinkEvent::Switched { from, to } => pus_link(from)
            .zip(pus_link(to))
            .map(|(from, to)| Event::LinkSwitch { from, to }),
        LinkEvent::BusyRefused {
            link, suppressed, ..
        } => pus_link(link).map(|link| Event::SecondConnectionRefused {
            link,
            suppressed: u32::try_from(suppressed).unwrap_or(u32::MAX),
        }),
        LinkEvent::EepDiscarded { link, .. } => {
            pus_link(link).map(|link| Event::EepReceived { link })
        }
        LinkEvent::FramingError { link, fault } => pus_link(link).map(|link| Event::FramingError {
            link,
            reason: framing_reason(fault),
        }),
        LinkEvent::Discarded { .. } | LinkEvent::TimeCode { .. } | LinkEvent::TmDropped { .. } => {
            None
        }
    };
    if let Some(event) = pus_event {
        out.emit(event);
    }
}

/// The link event as a log line whose data are fields (`link`, `peer`, ...), for JSON logs.
fn log_link_event(event: &LinkEvent) {
    match event {
        LinkEvent::Up { link, peer } => info!(event = "up", %link, %peer, "link event"),
        LinkEvent::Down { link, reason } => info!(event = "down", %link, %reason, "link event"),
        LinkEvent::Switched { from, to } => info!(event = "switched", %from, %to, "link event"),
        LinkEvent::BusyRefused {
            link,
            peer,
            suppressed,
        } => info!(event = "busy_refused", %link, %peer, suppressed, "link event"),
        LinkEvent::EepDiscarded {
            link,
            len,
            at_link_loss,
        } => info!(event = "eep_discarded", %link, len, at_link_loss, "link event"),
        LinkEvent::FramingError { link, fault } => info!(
            event = "framing_error",
            %link,
            reason = framing_reason(*fault).name(),
            "link event"
        ),
        LinkEvent::Discarded { link, reason } => {
            info!(event = "discarded", %link, %reason, "link event");
        }
        LinkEvent::TimeCode { link, code } => info!(event = "time_code", %link, code, "link event"),
        LinkEvent::TmDropped { route, len } => {
            info!(event = "tm_dropped", %route, len, "link event");
        }
    }
}

fn framing_reason(fault: FramingFault) -> FramingReason {
    match fault {
        FramingFault::UnknownFlag(_) | FramingFault::PacketVersion(_) => FramingReason::UnknownFlag,
        FramingFault::ReservedNotZero(_) => FramingReason::ReservedNotZero,
        FramingFault::PacketTooLong { .. } | FramingFault::TimeCodeLength(_) => {
            FramingReason::Oversize
        }
    }
}
