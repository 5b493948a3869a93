//! The external road as the front wheel met it, recorded against distance, so the rear wheel
//! crosses exactly the same road one wheelbase later whatever the speed history.

use std::collections::VecDeque;

use super::snapshot::{Decoder, Encoder};

/// Longest record a saved state may hold (a wheelbase at one piece per nanosecond-scale step).
const MAX_SAVED_PIECES: usize = 1 << 24;

/// One piece of recorded road: from `start` on, `height + slope * (s - start)`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Piece {
    start: f64,
    height: f64,
    slope: f64,
}

/// Road heights the front wheel has seen, as linear pieces in distance.
#[derive(Clone, Debug, PartialEq)]
pub struct RoadRecord {
    pieces: VecDeque<Piece>,
}

impl RoadRecord {
    /// A record of a ride starting at distance `start` on `height`: the road behind the start
    /// is level at `height` and stays so, so whatever the front wheel meets from `start` on
    /// (even a change recorded at `start` itself, standing still before the first step)
    /// reaches the rear wheel one wheelbase later.
    pub fn new(start: f64, height: f64) -> Self {
        let mut pieces = VecDeque::with_capacity(64);
        pieces.push_back(Piece {
            start,
            height,
            slope: 0.0,
        });
        RoadRecord { pieces }
    }

    /// From distance `start` on, the front wheel meets `height + slope * (s - start)`.
    pub fn record(&mut self, start: f64, height: f64, slope: f64) {
        let piece = Piece {
            start,
            height,
            slope,
        };
        // The first piece is under the rear wheel (at the start: the level road behind it):
        // never replaced.
        let replaceable = self.pieces.len() > 1;
        match self.pieces.back_mut() {
            // Standing still, the road under the wheel changes in place: keep the latest.
            Some(last) if replaceable && last.start >= start => *last = piece,
            Some(last)
                if last.slope == slope && last.height + slope * (start - last.start) == height => {}
            _ => self.pieces.push_back(piece),
        }
    }

    /// Forgets the road behind distance `s` (the rear wheel's position never decreases).
    pub fn forget_before(&mut self, s: f64) {
        while self.pieces.len() > 1 && self.pieces[1].start <= s {
            self.pieces.pop_front();
        }
    }

    /// Height and slope at distance `s` without forgetting anything.
    #[inline]
    pub fn lookup(&self, s: f64) -> (f64, f64) {
        // Pieces are few (about a wheelbase's worth); search from the newest.
        let piece = self
            .pieces
            .iter()
            .rev()
            .find(|p| p.start <= s)
            .unwrap_or(&self.pieces[0]);
        if s < piece.start {
            return (piece.height, 0.0);
        }
        (piece.height + piece.slope * (s - piece.start), piece.slope)
    }

    /// Whether a piece starts strictly between distances `a` and `b`: a change of slope (or a
    /// step) that no cubic through the heights and slopes at `a` and `b` follows.
    pub fn has_knot_within(&self, a: f64, b: f64) -> bool {
        // Collinear pieces are never recorded apart; before the first one the road is flat.
        self.pieces
            .iter()
            .enumerate()
            .any(|(i, p)| p.start > a && p.start < b && (i > 0 || p.slope != 0.0))
    }

    /// Writes the record.
    pub fn save(&self, e: &mut Encoder) {
        e.u64(self.pieces.len() as u64);
        for p in &self.pieces {
            e.f64(p.start);
            e.f64(p.height);
            e.f64(p.slope);
        }
    }

    /// Reads a record written by [`RoadRecord::save`].
    pub fn load(d: &mut Decoder) -> Result<Self, String> {
        let n = d.u64()? as usize;
        if n == 0 || n > MAX_SAVED_PIECES {
            return Err(format!("FMU state: implausible road record length {n}"));
        }
        let mut pieces = VecDeque::with_capacity(n);
        for _ in 0..n {
            pieces.push_back(Piece {
                start: d.f64()?,
                height: d.f64()?,
                slope: d.f64()?,
            });
        }
        Ok(RoadRecord { pieces })
    }

    /// Number of pieces held (bounded by the wheelbase over the recording interval).
    pub fn len(&self) -> usize {
        self.pieces.len()
    }

    /// Never true: a record always holds its first height.
    pub fn is_empty(&self) -> bool {
        self.pieces.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn staircase_is_replayed_in_distance() {
        let mut r = RoadRecord::new(0.0, 0.1);
        r.record(1.0, 0.2, 0.0);
        r.record(2.0, 0.3, 0.5);
        assert_eq!(r.lookup(-1.0), (0.1, 0.0));
        assert_eq!(r.lookup(0.5), (0.1, 0.0));
        assert_eq!(r.lookup(1.0), (0.2, 0.0));
        assert_eq!(r.lookup(3.0), (0.8, 0.5));
        r.forget_before(2.1);
        assert_eq!(r.lookup(2.5), (0.55, 0.5));
        assert_eq!(r.len(), 1);
    }

    #[test]
    fn standing_still_keeps_the_latest_height() {
        let mut r = RoadRecord::new(0.0, 0.0);
        r.record(0.5, 0.1, 0.0);
        r.record(0.5, 0.4, 0.0);
        assert_eq!(r.len(), 2);
        assert_eq!(r.lookup(0.5), (0.4, 0.0));
    }

    #[test]
    fn the_road_behind_the_start_stays_level_at_the_first_height() {
        let mut r = RoadRecord::new(0.0, 0.1);
        // The same road again adds nothing.
        r.record(0.0, 0.1, 0.0);
        assert_eq!(r.len(), 1);
        // A change at the start itself, twice (standing still): behind it the first height.
        r.record(0.0, 0.3, 0.0);
        r.record(0.0, 0.2, 0.5);
        assert_eq!(r.len(), 2);
        assert_eq!(r.lookup(-1e-9), (0.1, 0.0));
        assert_eq!(r.lookup(0.0), (0.2, 0.5));
        assert!(r.has_knot_within(-1.0, 1.0));
        r.forget_before(0.0);
        assert_eq!(r.lookup(1.0), (0.7, 0.5));
    }
}
