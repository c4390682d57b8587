//! Request verification, ST[1] (ECSS-E-ST-70-41C section 6.1; ICD section 3.2), as the services
//! use it: every TC gets exactly one acceptance report (1,1 only if its acceptance flag asks, 1,2
//! always), counted here for the status report. What follows acceptance (start, completion) is
//! carried by the type-state tokens of `pus::verification`, which each service consumes with the
//! report it produces.

use pus::failure::FailureNotice;
use pus::tc::TcRejection;
use pus::verification::{self, Accepted};
use tracing::warn;
use transport::{LinkId, Route};

use super::{Outbox, Request};

/// TCs accepted and rejected since start (HK fields `tcs_accepted`, `tcs_rejected`).
#[derive(Debug, Default, Clone, Copy)]
pub(crate) struct TcCounts {
    pub(crate) accepted: u32,
    pub(crate) rejected: u32,
}

impl Outbox {
    /// Accepts `request`: sends its 1,1 if asked and returns the token of its later reports.
    pub(crate) fn accept(&mut self, request: Request) -> Accepted {
        self.tcs.accepted = self.tcs.accepted.wrapping_add(1);
        let (accepted, report) = verification::accept(&request.header);
        self.send_opt(request.route(), report);
        accepted
    }

    /// Refuses a well-formed TC (busy, no such image, parameter cross-check): its 1,2.
    pub(crate) fn reject(&mut self, request: Request, notice: FailureNotice) {
        let header = &request.header;
        warn!(message_type = %header.message_type, %notice, "TC refused");
        self.tcs.rejected = self.tcs.rejected.wrapping_add(1);
        let message = verification::reject_header(header, notice);
        self.send(request.route(), message);
    }

    /// Refuses a packet that is not a valid TC: its 1,2 when a request ID could be read.
    pub(crate) fn reject_unparsed(&mut self, link: LinkId, rejection: &TcRejection) {
        warn!(%link, error = %rejection.error, "TC rejected");
        self.tcs.rejected = self.tcs.rejected.wrapping_add(1);
        self.send_opt(Route::ReplyTo(link), verification::reject(rejection));
    }

    /// The TCs accepted and rejected so far.
    pub(crate) fn tc_counts(&self) -> TcCounts {
        self.tcs
    }
}
