//! TM routing and failover between the nominal and redundant links (IPU ICD section 1), as a pure
//! state machine: no sockets, no tasks. The link tasks hold it behind a mutex.
//!
//! Rules:
//! - who holds each port follows [`crate::ownership`];
//! - a reply goes out on the link its TC came in on; unsolicited TM on the active link, the one that
//!   last carried a valid TC (nominal at start). Following a valid TC is not a link switch: the
//!   switch (its event and its count) is the failover, when unsolicited TM must leave the active
//!   link because that link is down (lost, or not up yet while the other one comes up);
//! - a TM for a link that is down goes to its partner if that is up, else into the hold queue, which
//!   is flushed into the first link to come up;
//! - when a link is lost, everything still queued for it (and the batch that was being written) moves
//!   to its partner or to the hold queue, in order, and the active link switches to the partner;
//! - all TM held (link queues and hold queue together) is bounded by `depth`. When a new TM would
//!   exceed it, the oldest unsolicited TM is dropped; if only replies are held, the oldest reply of
//!   the queue that holds the most is dropped (a link that does not read pays for its own backlog,
//!   not with its partner's replies). The newest TM is always accepted. The batch a writer has in flight is outside the
//!   queues; when it comes back from a lost link the same rule trims the total to `depth`;
//! - the raw-CCSDS ground port is outside the pair: it gets replies to its own TCs and a copy of every
//!   unsolicited TM while it is connected, in its own queue bounded by `depth` (oldest dropped). TM
//!   for it while it is down is dropped. With the ground tap on, it also gets a copy of every reply
//!   sent on the SpaceWire links (the 220,x results included), so that the ground sees all the TM.

use std::collections::VecDeque;

use std::time::Duration;

use bytes::Bytes;
use tokio::time::Instant;

use crate::config::{LinkId, Route};
use crate::event::LinkEvent;
use crate::ownership::{Arrival, Owner, Promotion, RefusalLimiter, Ticket};

/// A TM packet waiting for a link.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct QueuedTm {
    /// Submission order, to find the oldest TM across queues.
    pub seq: u64,
    pub route: Route,
    pub packet: Bytes,
}

#[derive(Debug, Default)]
struct Slot {
    /// Who holds the port (the generation of the connection serving it, if one is up).
    owner: Owner,
    refusals: RefusalLimiter,
    queue: VecDeque<QueuedTm>,
}

/// Routing state of the three ports.
#[derive(Debug)]
pub(crate) struct Router {
    slots: [Slot; 3],
    hold: VecDeque<QueuedTm>,
    active: LinkId,
    depth: usize,
    reconnect_grace: Duration,
    next_seq: u64,
    next_generation: u64,
    switches: u64,
    dropped: u64,
    ground_tap: bool,
}

/// What becomes of a connection that arrives, or of a candidate that checks its handover.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Admission {
    /// The connection serves the port from now on, as this generation.
    Serve(u64),
    /// The connection waits in the handover as this candidate (see [`Router::promote`]).
    Wait(Ticket),
    /// Still waiting: until this instant, or (`None`) until the old connection has ended.
    Pending(Option<Instant>),
    /// The connection is refused.
    Refuse,
}

/// What a writer gets when it asks for work.
#[derive(Debug, PartialEq, Eq)]
pub(crate) enum Batch {
    /// The connection is no longer the one serving the link: stop.
    Stale,
    /// TM to write, oldest first (empty: wait for more).
    Work(Vec<QueuedTm>),
}

impl Router {
    /// A router bounding the TM it holds to `depth`, handing a link over after `reconnect_grace`.
    pub fn new(depth: usize, reconnect_grace: Duration) -> Self {
        Self {
            slots: Default::default(),
            hold: VecDeque::new(),
            active: LinkId::Nominal,
            depth: depth.max(1),
            reconnect_grace,
            next_seq: 0,
            next_generation: 0,
            switches: 0,
            dropped: 0,
            ground_tap: false,
        }
    }

    /// With `tap`, the raw-CCSDS port also gets a copy of the replies sent on the SpaceWire links.
    pub fn with_ground_tap(mut self, tap: bool) -> Self {
        self.ground_tap = tap;
        self
    }

    pub fn is_up(&self, link: LinkId) -> bool {
        self.generation(link).is_some()
    }

    /// The generation of the connection serving `link`, if one is up.
    pub fn generation(&self, link: LinkId) -> Option<u64> {
        self.slots[link.index()].owner.generation()
    }

    pub fn active(&self) -> LinkId {
        self.active
    }

    pub fn switches(&self) -> u64 {
        self.switches
    }

    pub fn dropped(&self) -> u64 {
        self.dropped
    }

    /// TM held for the failover pair (their queues and the hold queue).
    pub fn held(&self) -> usize {
        self.slots[0].queue.len() + self.slots[1].queue.len() + self.hold.len()
    }

    /// TM held for one port.
    pub fn queued(&self, link: LinkId) -> usize {
        self.slots[link.index()].queue.len()
    }

    /// A connection arrived on `link` at `now`; `owner_closed` says whether the client of the
    /// connection serving it (by generation) has already closed at the socket.
    pub fn arrive(
        &mut self,
        link: LinkId,
        now: Instant,
        owner_closed: Option<(u64, bool)>,
        events: &mut Vec<LinkEvent>,
    ) -> Admission {
        match self.slots[link.index()].owner.arrive(now, owner_closed) {
            Arrival::Take => Admission::Serve(self.occupy(link, events)),
            Arrival::Candidate(ticket) => Admission::Wait(ticket),
            Arrival::Refuse => Admission::Refuse,
        }
    }

    /// Where the candidate `ticket` of `link` stands at `now`; it is connected if its turn came.
    pub fn promote(
        &mut self,
        link: LinkId,
        ticket: Ticket,
        now: Instant,
        events: &mut Vec<LinkEvent>,
    ) -> Admission {
        match self.slots[link.index()].owner.promote(ticket, now) {
            Promotion::Take => Admission::Serve(self.occupy(link, events)),
            Promotion::Wait(until) => Admission::Pending(until),
            Promotion::Refused => Admission::Refuse,
        }
    }

    /// The candidate `ticket` of `link` gives up waiting.
    pub fn withdraw(&mut self, link: LinkId, ticket: Ticket) {
        self.slots[link.index()].owner.withdraw(ticket);
    }

    /// A connection was refused on `link` at `now`: `Some(suppressed)` if it is to raise the
    /// refusal event (at most one per `interval`), `None` if it is only counted.
    pub fn refused(&mut self, link: LinkId, now: Instant, interval: Duration) -> Option<u64> {
        self.slots[link.index()].refusals.refuse(now, interval)
    }

    /// Gives `link` to a new connection: held TM goes to it, and if the active link is down, the
    /// active link fails over to it. Returns the connection's generation.
    fn occupy(&mut self, link: LinkId, events: &mut Vec<LinkEvent>) -> u64 {
        self.next_generation += 1;
        let generation = self.next_generation;
        self.slots[link.index()].owner.occupy(generation);
        if link.is_spacewire() {
            let held = std::mem::take(&mut self.hold);
            self.slots[link.index()].queue.extend(held);
            if !self.is_up(self.active) {
                self.switch_to(link, events);
            }
        }
        generation
    }

    /// The connection `generation` on `link` ended; `unsent` is what its writer had taken but not
    /// written, oldest first; `now` starts the link's handover. A stale generation is ignored.
    pub fn disconnect(
        &mut self,
        link: LinkId,
        generation: u64,
        unsent: Vec<QueuedTm>,
        now: Instant,
        events: &mut Vec<LinkEvent>,
    ) -> bool {
        let slot = &mut self.slots[link.index()];
        if !slot.owner.end(generation, now, self.reconnect_grace) {
            return false;
        }
        let mut orphans: VecDeque<QueuedTm> = unsent.into();
        orphans.extend(std::mem::take(&mut slot.queue));
        if !link.is_spacewire() {
            self.dropped += orphans.len() as u64;
            return true;
        }
        let partner = link.partner();
        if self.is_up(partner) {
            // The partner's own queue is newer than what the lost link had: put ours in seq order.
            let queue = &mut self.slots[partner.index()].queue;
            let mut merged: Vec<QueuedTm> = orphans.into_iter().chain(queue.drain(..)).collect();
            merged.sort_by_key(|tm| tm.seq);
            queue.extend(merged);
            if self.active == link {
                self.switch_to(partner, events);
            }
        } else {
            let mut merged: Vec<QueuedTm> =
                orphans.into_iter().chain(self.hold.drain(..)).collect();
            merged.sort_by_key(|tm| tm.seq);
            self.hold.extend(merged);
        }
        // The batch that was in flight was outside the queues: keep the bound.
        while self.held() > self.depth {
            self.drop_oldest(events);
        }
        true
    }

    /// The service saw a valid TC on `link`: unsolicited TM follows it (if the link is still up).
    /// This is the OBC's choice, not a failover: no event, no switch counted.
    pub fn mark_valid_tc(&mut self, link: LinkId) {
        if link.is_spacewire() && self.is_up(link) {
            self.active = link;
        }
    }

    /// The failover: unsolicited TM leaves the active link, which is down, for `to`.
    fn switch_to(&mut self, to: LinkId, events: &mut Vec<LinkEvent>) {
        if to != self.active {
            events.push(LinkEvent::Switched {
                from: self.active,
                to,
            });
            self.active = to;
            self.switches += 1;
        }
    }

    /// Queues one TM packet. Returns the links whose writers have new work.
    pub fn submit(
        &mut self,
        route: Route,
        packet: Bytes,
        events: &mut Vec<LinkEvent>,
    ) -> [bool; 3] {
        let mut wake = [false; 3];
        let seq = self.next_seq;
        self.next_seq += 1;
        let ground = LinkId::RawCcsds;
        let for_ground = match route {
            Route::ReplyTo(link) if link == ground => true,
            Route::ReplyTo(_) => self.ground_tap,
            Route::Unsolicited => true,
        };
        if for_ground {
            if self.is_up(ground) {
                let queue = &mut self.slots[ground.index()].queue;
                if queue.len() >= self.depth
                    && let Some(old) = queue.pop_front()
                {
                    self.dropped += 1;
                    events.push(LinkEvent::TmDropped {
                        route: old.route,
                        len: old.packet.len(),
                    });
                }
                let packet = packet.clone();
                queue.push_back(QueuedTm { seq, route, packet });
                wake[ground.index()] = true;
            } else if route == Route::ReplyTo(ground) {
                self.dropped += 1;
                events.push(LinkEvent::TmDropped {
                    route,
                    len: packet.len(),
                });
            }
            if route == Route::ReplyTo(ground) {
                return wake;
            }
        }
        if self.held() >= self.depth {
            self.drop_oldest(events);
        }
        let preferred = match route {
            Route::ReplyTo(link) => link,
            Route::Unsolicited => self.active,
        };
        let target = [preferred, preferred.partner()]
            .into_iter()
            .find(|link| self.is_up(*link));
        let tm = QueuedTm { seq, route, packet };
        match target {
            Some(link) => {
                self.slots[link.index()].queue.push_back(tm);
                wake[link.index()] = true;
            }
            None => self.hold.push_back(tm),
        }
        wake
    }

    /// Drops the oldest unsolicited TM held for the pair or, if all are replies, the oldest of the
    /// queue holding the most (ties: the one whose oldest is older). Every queue is in submission
    /// order, so its oldest is its front.
    fn drop_oldest(&mut self, events: &mut Vec<LinkEvent>) {
        let [nominal, redundant, _] = &mut self.slots;
        let queues = [&mut nominal.queue, &mut redundant.queue, &mut self.hold];
        let oldest_unsolicited = queues
            .iter()
            .enumerate()
            .filter_map(|(q, queue)| {
                queue
                    .iter()
                    .position(|tm| tm.route == Route::Unsolicited)
                    .map(|pos| (queue[pos].seq, q, pos))
            })
            .min()
            .map(|(_, q, pos)| (q, pos));
        let front_of_longest = || {
            queues
                .iter()
                .enumerate()
                .filter_map(|(q, queue)| {
                    let front = queue.front()?;
                    Some((queue.len(), std::cmp::Reverse(front.seq), q))
                })
                .max()
                .map(|(_, _, q)| (q, 0))
        };
        let victim = oldest_unsolicited.or_else(front_of_longest);
        if let Some((q, pos)) = victim
            && let Some(old) = queues[q].remove(pos)
        {
            self.dropped += 1;
            events.push(LinkEvent::TmDropped {
                route: old.route,
                len: old.packet.len(),
            });
        }
    }

    /// Takes up to `max_bytes` (at least one packet) of queued TM for the connection `generation`.
    pub fn take_batch(&mut self, link: LinkId, generation: u64, max_bytes: usize) -> Batch {
        let slot = &mut self.slots[link.index()];
        if slot.owner.generation() != Some(generation) {
            return Batch::Stale;
        }
        let mut batch = Vec::new();
        let mut bytes = 0;
        while let Some(tm) = slot.queue.front() {
            if !batch.is_empty() && bytes + tm.packet.len() > max_bytes {
                break;
            }
            bytes += tm.packet.len();
            batch.extend(slot.queue.pop_front());
        }
        Batch::Work(batch)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tm(byte: u8) -> Bytes {
        Bytes::from(vec![byte; 4])
    }

    const GRACE: Duration = Duration::from_millis(100);

    /// Connects a client on a link that is free.
    fn connect(router: &mut Router, link: LinkId, events: &mut Vec<LinkEvent>) -> Option<u64> {
        match router.arrive(link, Instant::now(), None, events) {
            Admission::Serve(generation) => Some(generation),
            _ => None,
        }
    }

    fn drain(router: &mut Router, link: LinkId, generation: u64) -> Vec<u8> {
        match router.take_batch(link, generation, usize::MAX) {
            Batch::Work(batch) => batch.iter().map(|tm| tm.packet[0]).collect(),
            Batch::Stale => panic!("stale connection"),
        }
    }

    #[test]
    fn replies_follow_their_tc_and_unsolicited_follows_the_last_valid_tc_without_a_switch() {
        let mut router = Router::new(16, GRACE);
        let mut events = Vec::new();
        let nominal = connect(&mut router, LinkId::Nominal, &mut events).unwrap();
        let redundant = connect(&mut router, LinkId::Redundant, &mut events).unwrap();
        assert!(events.is_empty(), "nominal is active from the start");
        router.submit(Route::ReplyTo(LinkId::Redundant), tm(1), &mut events);
        router.submit(Route::Unsolicited, tm(2), &mut events);
        router.mark_valid_tc(LinkId::Redundant);
        router.submit(Route::Unsolicited, tm(3), &mut events);
        // 2 000 alternating valid TCs: unsolicited TM follows each, and none is a switch.
        for k in 0..2000 {
            let link = if k % 2 == 0 {
                LinkId::Nominal
            } else {
                LinkId::Redundant
            };
            router.mark_valid_tc(link);
            assert_eq!(router.active(), link);
        }
        assert_eq!(drain(&mut router, LinkId::Nominal, nominal), vec![2]);
        assert_eq!(drain(&mut router, LinkId::Redundant, redundant), vec![1, 3]);
        assert!(events.is_empty(), "{events:?}");
        assert_eq!(router.switches(), 0);
        // Losing the active link (redundant, after the last TC) is the switch.
        router.disconnect(
            LinkId::Redundant,
            redundant,
            vec![],
            Instant::now(),
            &mut events,
        );
        assert_eq!(
            events,
            vec![LinkEvent::Switched {
                from: LinkId::Redundant,
                to: LinkId::Nominal
            }]
        );
        assert_eq!(router.switches(), 1);
        // Losing the other link is no switch (it comes back after its handover).
        let mut events = Vec::new();
        let after_grace = Instant::now() + GRACE;
        let Admission::Serve(redundant) =
            router.arrive(LinkId::Redundant, after_grace, None, &mut events)
        else {
            panic!("a handover nobody joined is over after the grace")
        };
        router.disconnect(
            LinkId::Redundant,
            redundant,
            vec![],
            Instant::now(),
            &mut events,
        );
        assert!(events.is_empty(), "{events:?}");
        assert_eq!(router.switches(), 1);
    }

    #[test]
    fn lost_link_hands_its_queue_and_in_flight_batch_to_the_partner_in_order() {
        let mut router = Router::new(16, GRACE);
        let mut events = Vec::new();
        let nominal = connect(&mut router, LinkId::Nominal, &mut events).unwrap();
        let redundant = connect(&mut router, LinkId::Redundant, &mut events).unwrap();
        for byte in 1..=4 {
            router.submit(Route::Unsolicited, tm(byte), &mut events);
        }
        router.submit(Route::ReplyTo(LinkId::Redundant), tm(5), &mut events);
        let Batch::Work(in_flight) = router.take_batch(LinkId::Nominal, nominal, 8) else {
            panic!()
        };
        assert_eq!(in_flight.len(), 2);
        assert!(router.disconnect(
            LinkId::Nominal,
            nominal,
            in_flight,
            Instant::now(),
            &mut events
        ));
        assert_eq!(
            events,
            vec![LinkEvent::Switched {
                from: LinkId::Nominal,
                to: LinkId::Redundant
            }]
        );
        assert_eq!(
            drain(&mut router, LinkId::Redundant, redundant),
            vec![1, 2, 3, 4, 5]
        );
        assert_eq!(router.take_batch(LinkId::Nominal, nominal, 8), Batch::Stale);
        // A stale disconnect changes nothing.
        assert!(!router.disconnect(
            LinkId::Nominal,
            nominal,
            vec![],
            Instant::now(),
            &mut events
        ));
    }

    #[test]
    fn tm_is_held_while_no_link_is_up_and_flushed_to_the_first_one_up() {
        let mut router = Router::new(16, GRACE);
        let mut events = Vec::new();
        router.submit(Route::ReplyTo(LinkId::Nominal), tm(1), &mut events);
        router.submit(Route::Unsolicited, tm(2), &mut events);
        assert_eq!(router.held(), 2);
        let redundant = connect(&mut router, LinkId::Redundant, &mut events).unwrap();
        assert_eq!(
            events,
            vec![LinkEvent::Switched {
                from: LinkId::Nominal,
                to: LinkId::Redundant
            }]
        );
        assert_eq!(drain(&mut router, LinkId::Redundant, redundant), vec![1, 2]);
    }

    #[test]
    fn full_queues_drop_the_oldest_unsolicited_then_the_oldest_reply() {
        let mut router = Router::new(3, GRACE);
        let mut events = Vec::new();
        router.submit(Route::ReplyTo(LinkId::Nominal), tm(1), &mut events);
        router.submit(Route::Unsolicited, tm(2), &mut events);
        router.submit(Route::Unsolicited, tm(3), &mut events);
        router.submit(Route::ReplyTo(LinkId::Nominal), tm(4), &mut events);
        router.submit(Route::ReplyTo(LinkId::Nominal), tm(5), &mut events);
        // 2 and 3 (unsolicited) went first; then the oldest reply, 1.
        router.submit(Route::ReplyTo(LinkId::Nominal), tm(6), &mut events);
        assert_eq!(router.dropped(), 3);
        assert_eq!(router.held(), 3);
        let nominal = connect(&mut router, LinkId::Nominal, &mut events).unwrap();
        assert_eq!(drain(&mut router, LinkId::Nominal, nominal), vec![4, 5, 6]);
        let dropped: Vec<_> = events
            .iter()
            .filter_map(|e| match e {
                LinkEvent::TmDropped { route, .. } => Some(*route),
                _ => None,
            })
            .collect();
        assert_eq!(
            dropped,
            vec![
                Route::Unsolicited,
                Route::Unsolicited,
                Route::ReplyTo(LinkId::Nominal)
            ]
        );
    }

    #[test]
    fn a_backlog_of_replies_on_a_link_that_does_not_read_does_not_evict_its_partners_replies() {
        let mut router = Router::new(4, GRACE);
        let mut events = Vec::new();
        let _deaf = connect(&mut router, LinkId::Nominal, &mut events).unwrap();
        let redundant = connect(&mut router, LinkId::Redundant, &mut events).unwrap();
        for byte in 1..=3 {
            router.submit(Route::ReplyTo(LinkId::Nominal), tm(byte), &mut events);
        }
        // The partner's reply, then the deaf link's flood goes on: its own oldest go.
        router.submit(Route::ReplyTo(LinkId::Redundant), tm(10), &mut events);
        for byte in 4..=9 {
            router.submit(Route::ReplyTo(LinkId::Nominal), tm(byte), &mut events);
        }
        assert_eq!(router.held(), 4);
        assert_eq!(router.dropped(), 6);
        assert_eq!(drain(&mut router, LinkId::Redundant, redundant), vec![10]);
        assert_eq!(router.queued(LinkId::Nominal), 3);
    }

    #[test]
    fn batch_returned_by_a_lost_link_keeps_the_bound() {
        let mut router = Router::new(3, GRACE);
        let mut events = Vec::new();
        let nominal = connect(&mut router, LinkId::Nominal, &mut events).unwrap();
        for byte in 1..=3 {
            router.submit(Route::Unsolicited, tm(byte), &mut events);
        }
        let Batch::Work(in_flight) = router.take_batch(LinkId::Nominal, nominal, 8) else {
            panic!()
        };
        for byte in 4..=5 {
            router.submit(Route::Unsolicited, tm(byte), &mut events);
        }
        assert_eq!(router.held(), 3);
        router.disconnect(
            LinkId::Nominal,
            nominal,
            in_flight,
            Instant::now(),
            &mut events,
        );
        assert_eq!(router.held(), 3);
        assert_eq!(router.dropped(), 2);
        let redundant = connect(&mut router, LinkId::Redundant, &mut events).unwrap();
        assert_eq!(
            drain(&mut router, LinkId::Redundant, redundant),
            vec![3, 4, 5]
        );
    }

    #[test]
    fn second_client_on_a_busy_link_is_refused_and_a_handover_waits_for_the_grace() {
        let mut router = Router::new(4, GRACE);
        let mut events = Vec::new();
        let t0 = Instant::now();
        let first = connect(&mut router, LinkId::Nominal, &mut events).unwrap();
        let live = Some((first, false));
        assert_eq!(
            router.arrive(LinkId::Nominal, t0, live, &mut events),
            Admission::Refuse
        );
        assert!(connect(&mut router, LinkId::Redundant, &mut events).is_some());
        // TM for the nominal link while it is handed over waits on the partner, not lost.
        router.disconnect(LinkId::Nominal, first, vec![], t0, &mut events);
        let Admission::Wait(ticket) = router.arrive(LinkId::Nominal, t0, None, &mut events) else {
            panic!("a connection in the handover waits")
        };
        assert!(!router.is_up(LinkId::Nominal));
        let later = t0 + GRACE / 2;
        assert_eq!(
            router.promote(LinkId::Nominal, ticket, later, &mut events),
            Admission::Pending(Some(t0 + GRACE))
        );
        let Admission::Serve(second) =
            router.promote(LinkId::Nominal, ticket, t0 + GRACE, &mut events)
        else {
            panic!("the newest candidate is served at the end of the grace")
        };
        assert_eq!(router.generation(LinkId::Nominal), Some(second));
        assert!(second > first);
    }

    #[test]
    fn refusals_raise_at_most_one_event_per_interval_per_port() {
        let mut router = Router::new(4, GRACE);
        let t0 = Instant::now();
        let second = Duration::from_secs(1);
        assert_eq!(router.refused(LinkId::Nominal, t0, second), Some(0));
        assert_eq!(router.refused(LinkId::Nominal, t0, second), None);
        assert_eq!(
            router.refused(LinkId::Redundant, t0, second),
            Some(0),
            "each port has its own limit"
        );
        assert_eq!(
            router.refused(LinkId::Nominal, t0 + second, second),
            Some(1)
        );
    }

    #[test]
    fn the_ground_tap_copies_the_links_replies_to_the_ground_port() {
        let mut events = Vec::new();
        let mut plain = Router::new(8, GRACE);
        let mut tapped = Router::new(8, GRACE).with_ground_tap(true);
        for router in [&mut plain, &mut tapped] {
            let obc = connect(router, LinkId::Nominal, &mut events).unwrap();
            let ground = connect(router, LinkId::RawCcsds, &mut events).unwrap();
            router.submit(Route::ReplyTo(LinkId::Nominal), tm(1), &mut events);
            router.submit(Route::Unsolicited, tm(2), &mut events);
            router.submit(Route::ReplyTo(LinkId::RawCcsds), tm(3), &mut events);
            // The OBC gets its reply and the unsolicited TM either way, never the ground's reply.
            assert_eq!(drain(router, LinkId::Nominal, obc), vec![1, 2]);
            let expected = if router.ground_tap {
                vec![1, 2, 3]
            } else {
                vec![2, 3]
            };
            assert_eq!(drain(router, LinkId::RawCcsds, ground), expected);
        }
        assert_eq!(plain.dropped(), 0);
        assert_eq!(tapped.dropped(), 0);
    }

    #[test]
    fn ground_port_gets_its_replies_and_a_copy_of_unsolicited_tm() {
        let mut router = Router::new(4, GRACE);
        let mut events = Vec::new();
        let ground = connect(&mut router, LinkId::RawCcsds, &mut events).unwrap();
        let nominal = connect(&mut router, LinkId::Nominal, &mut events).unwrap();
        router.submit(Route::ReplyTo(LinkId::RawCcsds), tm(1), &mut events);
        router.submit(Route::Unsolicited, tm(2), &mut events);
        router.submit(Route::ReplyTo(LinkId::Nominal), tm(3), &mut events);
        assert_eq!(drain(&mut router, LinkId::RawCcsds, ground), vec![1, 2]);
        assert_eq!(drain(&mut router, LinkId::Nominal, nominal), vec![2, 3]);
        assert_eq!(router.active(), LinkId::Nominal);
        // While the ground port is down, its replies are dropped and counted.
        router.disconnect(
            LinkId::RawCcsds,
            ground,
            vec![],
            Instant::now(),
            &mut events,
        );
        router.submit(Route::ReplyTo(LinkId::RawCcsds), tm(4), &mut events);
        assert_eq!(router.dropped(), 1);
        assert_eq!(router.held(), 0);
    }

    #[test]
    fn valid_tc_on_a_down_link_does_not_switch() {
        let mut router = Router::new(4, GRACE);
        let mut events = Vec::new();
        connect(&mut router, LinkId::Nominal, &mut events);
        router.mark_valid_tc(LinkId::Redundant);
        router.mark_valid_tc(LinkId::RawCcsds);
        assert_eq!(router.active(), LinkId::Nominal);
        assert!(events.is_empty());
    }
}
