//! The streaming unit's controller: which pixel is accepted, which neighbourhood enters
//! the front or a trip slot, and which result leaves, edge by edge. Both models run this
//! one controller, so their handshakes fall on the same edges by construction; they
//! differ in where the data decisions come from ([`Oracle`]): the clocked model reads
//! them off its cores' results, the fast model off the untimed model's outputs.
//!
//! Per edge, from the state before it:
//! 1. a result leaves when the reorder buffer holds the next one in raster order and
//!    `M_TREADY` is high;
//! 2. a pixel enters when `S_TVALID` and `S_TREADY` are high; `S_TREADY` is low when the
//!    line buffers hold every pixel that the oldest neighbourhood not yet formed still
//!    needs, or the frame is in;
//! 3. on a trip edge (cycle divisible by `trip_ii`) the slot whose turn it is finishes its
//!    trip: the result goes to the reorder buffer, or the slot starts another trip; a free
//!    slot takes the iteration queue's head;
//! 4. a front neighbourhood that entered `front latency` cycles ago finishes: to the
//!    reorder buffer, or to the iteration queue;
//! 5. on a front edge (cycle divisible by `front_ii`) the job FIFO's head enters the
//!    front, if the iteration queue has room for every neighbourhood in the front;
//! 6. the next pixel in raster order whose neighbourhood the line buffers hold gets its
//!    reorder-buffer entry: a border pixel or a neighbourhood with a non-finite
//!    coordinate gets its result at once, the others a place in the job FIFO.

use std::collections::VecDeque;

/// What a pixel's result needs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Class {
    /// On the frame's border: no neighbourhood.
    Border,
    /// A coordinate of its neighbourhood is a NaN or an infinity: reported, not computed.
    NonFinite,
    /// Computed by the front and, while it iterates, the trip slots.
    Compute,
}

/// Where the controller's data decisions come from, and where it tells a model to move
/// a neighbourhood's words.
pub trait Oracle {
    /// Pixel `q`'s class, when its neighbourhood is formed (the model captures it).
    fn class(&mut self, q: usize) -> Class;
    /// Pixel `q` enters the front on edge `t`.
    fn front_start(&mut self, q: usize, t: u64);
    /// Whether pixel `q`, at the front's end, is done (else it goes on to a trip).
    fn front_done(&mut self, q: usize, t0: u64) -> bool;
    /// Pixel `q` starts a trip in `slot` on edge `t` (`first`: from the queue).
    fn trip_start(&mut self, slot: u32, q: usize, first: bool, t: u64);
    /// Whether pixel `q`'s trip in `slot`, entered on edge `t0`, ended its iteration.
    fn trip_done(&mut self, slot: u32, q: usize, t0: u64) -> bool;
}

/// The sizes the controller works with.
#[derive(Clone, Copy, Debug)]
pub struct FlowShape {
    /// Pixels per line.
    pub width: usize,
    /// Lines per frame.
    pub height: usize,
    /// Cycles between front entries.
    pub front_ii: u64,
    /// Cycles from a front entry to its results.
    pub front_latency: u64,
    /// Cycles between trip entries.
    pub trip_ii: u64,
    /// Cycles from a trip's entry to its slot's next turn.
    pub trip_period: u64,
    /// Trip slots.
    pub slots: usize,
    /// Places in the job FIFO.
    pub job_fifo: usize,
    /// Places in the iteration queue (the front counts against it).
    pub queue: usize,
    /// Places in the reorder buffer.
    pub rob: usize,
}

/// The controller's state.
#[derive(Clone, Debug)]
pub struct Flow {
    /// The sizes.
    pub shape: FlowShape,
    /// Pixels accepted.
    pub in_cnt: usize,
    /// Results with a reorder-buffer entry.
    pub alloc_cnt: usize,
    /// Results handed over.
    pub out_cnt: usize,
    /// The job FIFO: pixels whose neighbourhood waits for the front.
    pub jobs: VecDeque<usize>,
    /// Neighbourhoods in the front: (entry edge, pixel).
    pub front: VecDeque<(u64, usize)>,
    /// The iteration queue: pixels waiting for a free trip slot.
    pub queue: VecDeque<usize>,
    /// Each trip slot's pixel and the edge its trip began.
    pub slots: Vec<Option<(usize, u64)>>,
    /// Which reorder-buffer places hold a result.
    pub rob: Vec<bool>,
    /// What was counted.
    pub stats: FlowStats,
    /// The edge's phase in the front's interval and in the trips' (the cycle modulo
    /// each), and the slot whose turn the next trip edge is.
    pub front_phase: u64,
    /// The cycle modulo `trip_ii`.
    pub trip_phase: u64,
    /// The slot of the last trip edge.
    pub slot_turn: usize,
    /// The reorder-buffer places of the next result out and the next allocated, and the
    /// next allocated pixel's column and row.
    out_ptr: usize,
    alloc_ptr: usize,
    alloc_col: usize,
    alloc_row: usize,
}

/// What the controller counted.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct FlowStats {
    /// Edges with S_TVALID high and S_TREADY low.
    pub in_stall: u64,
    /// Edges with M_TVALID high and M_TREADY low.
    pub out_stall: u64,
    /// Neighbourhoods that entered the front.
    pub front_jobs: u64,
    /// Trips started.
    pub trips: u64,
    /// The edge of the first input handshake.
    pub first_in: Option<u64>,
    /// The edge of the first output handshake.
    pub first_out: Option<u64>,
    /// The edge of the last output handshake.
    pub last_out: Option<u64>,
}

/// The handshakes of one edge.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Edge {
    /// The pixel accepted.
    pub input: Option<usize>,
    /// The result handed over.
    pub output: Option<usize>,
}

impl Flow {
    /// The controller after reset: every buffer empty.
    pub fn new(shape: FlowShape) -> Self {
        Self {
            shape,
            in_cnt: 0,
            alloc_cnt: 0,
            out_cnt: 0,
            jobs: VecDeque::new(),
            front: VecDeque::new(),
            queue: VecDeque::new(),
            slots: vec![None; shape.slots],
            rob: vec![false; shape.rob],
            stats: FlowStats::default(),
            front_phase: 0,
            trip_phase: 0,
            slot_turn: 0,
            out_ptr: 0,
            alloc_ptr: 0,
            alloc_col: 0,
            alloc_row: 0,
        }
    }

    fn pixels(&self) -> usize {
        self.shape.width * self.shape.height
    }

    /// `S_TREADY` before the next edge.
    pub fn s_tready(&self) -> bool {
        self.in_cnt < self.pixels() && self.in_cnt < self.alloc_cnt + self.shape.width + 2
    }

    /// `M_TVALID` before the next edge.
    pub fn m_tvalid(&self) -> bool {
        self.out_cnt < self.pixels() && self.rob[self.out_ptr]
    }

    /// Whether every result has been handed over.
    pub fn finished(&self) -> bool {
        self.out_cnt == self.pixels()
    }

    /// Whether pixel `q` is on the border.
    pub fn border(&self, q: usize) -> bool {
        let w = self.shape.width;
        self.border_at(q / w, q % w)
    }

    fn border_at(&self, r: usize, c: usize) -> bool {
        r == 0 || c == 0 || r + 1 >= self.shape.height || c + 1 >= self.shape.width
    }

    fn wrap(x: &mut usize, n: usize) {
        *x += 1;
        if *x == n {
            *x = 0;
        }
    }

    /// Edge `t` (from 1): the handshakes and moves of the list above.
    pub fn tick(&mut self, t: u64, s_tvalid: bool, m_tready: bool, o: &mut impl Oracle) -> Edge {
        let mut e = Edge::default();
        let s_tready = self.s_tready();
        let m_tvalid = self.m_tvalid();
        let (in_before, out_before) = (self.in_cnt, self.out_cnt);
        let sh = self.shape;
        self.front_phase += 1;
        if self.front_phase == sh.front_ii {
            self.front_phase = 0;
        }
        self.trip_phase += 1;
        let trip_edge = self.trip_phase == sh.trip_ii;
        if trip_edge {
            self.trip_phase = 0;
        }
        if m_tvalid && m_tready {
            let q = self.out_cnt;
            self.rob[self.out_ptr] = false;
            Self::wrap(&mut self.out_ptr, sh.rob);
            self.out_cnt += 1;
            e.output = Some(q);
            self.stats.first_out.get_or_insert(t);
            self.stats.last_out = Some(t);
        } else if m_tvalid {
            self.stats.out_stall += 1;
        }
        if s_tvalid && s_tready {
            e.input = Some(self.in_cnt);
            self.in_cnt += 1;
            self.stats.first_in.get_or_insert(t);
        } else if s_tvalid {
            self.stats.in_stall += 1;
        }
        if sh.slots > 0 && trip_edge {
            Self::wrap(&mut self.slot_turn, sh.slots);
            let j = self.slot_turn;
            if let Some((q, t0)) = self.slots[j] {
                debug_assert_eq!(t0 + sh.trip_period, t);
                if o.trip_done(j as u32, q, t0) {
                    self.rob[q % sh.rob] = true;
                    self.slots[j] = None;
                } else {
                    self.slots[j] = Some((q, t));
                    self.stats.trips += 1;
                    o.trip_start(j as u32, q, false, t);
                }
            }
            if self.slots[j].is_none()
                && let Some(q) = self.queue.pop_front()
            {
                self.slots[j] = Some((q, t));
                self.stats.trips += 1;
                o.trip_start(j as u32, q, true, t);
            }
        }
        if let Some(&(t0, q)) = self.front.front()
            && t0 + sh.front_latency == t
        {
            self.front.pop_front();
            if o.front_done(q, t0) {
                self.rob[q % sh.rob] = true;
            } else {
                self.queue.push_back(q);
            }
        }
        if self.front_phase == 0
            && self.queue.len() + self.front.len() < sh.queue
            && let Some(q) = self.jobs.pop_front()
        {
            self.front.push_back((t, q));
            self.stats.front_jobs += 1;
            o.front_start(q, t);
        }
        let q = self.alloc_cnt;
        let n = self.pixels();
        let formed = q + sh.width + 1 < in_before || in_before == n;
        if q < n && formed && q - out_before < sh.rob {
            let class = if self.border_at(self.alloc_row, self.alloc_col) {
                Some(Class::Border)
            } else if self.jobs.len() < sh.job_fifo {
                Some(o.class(q))
            } else {
                None
            };
            if let Some(class) = class {
                if class == Class::Compute {
                    self.jobs.push_back(q);
                } else {
                    self.rob[self.alloc_ptr] = true;
                }
                self.alloc_cnt += 1;
                Self::wrap(&mut self.alloc_ptr, sh.rob);
                Self::wrap(&mut self.alloc_col, sh.width);
                if self.alloc_col == 0 {
                    self.alloc_row += 1;
                }
            }
        }
        e
    }
}
