//! The immutable part of a simulation: parameters, mechanics, the coupled continuous systems of
//! every contact mode, and where each weighting filter sits in the state.

use nalgebra::DVector;

use super::contact_events::{DenseSystem, Locator};
use super::contact_screen::ContactScreen;
use super::dynamics::{
    coupled_accel_column, coupled_system, filter_weights, ContactMode, LinearSystem, Mechanics,
    RoadSample, Site, CHANNELS, CHANNEL_COUNT, FILTERS, FILTER_COUNT, MECH,
};
use super::hand_arm::ChainPlant;
use super::layout::{block_start, PADDED};
use super::params::Params;
use super::vehicle_accel::WD_ORDER;
use super::weighting::{state_space, StateSpace, Weighting};

/// A weighting filter's place in the coupled state and its output row.
#[derive(Clone, Debug)]
pub struct FilterBlock {
    /// First state index of the filter.
    pub start: usize,
    /// Output coefficients over the filter's own states (`a_w = c . x[start..]`).
    pub c: Vec<f64>,
}

impl FilterBlock {
    /// End (exclusive) of the filter's states.
    pub fn end(&self) -> usize {
        self.start + self.c.len()
    }
}

/// Parameters and everything derived from them that never changes during a ride.
#[derive(Clone, Debug)]
pub struct Plant {
    /// The parameters the plant was built from.
    pub params: Params,
    /// Mechanics in matrix form.
    pub mech: Mechanics,
    /// Coupled continuous systems, in [`ContactMode::ALL`] order.
    systems: [LinearSystem; ContactMode::COUNT],
    /// Filter blocks in [`FILTERS`] order.
    pub filters: Vec<FilterBlock>,
    /// Per weighted channel ([`CHANNELS`] order), the weights of the filter outputs.
    pub channel_weights: [[f64; FILTER_COUNT]; CHANNEL_COUNT],
    /// The coupled system's column of the vehicle acceleration (`x' = ... + ba a`).
    pub accel_column: DVector<f64>,
    /// The Wd filter of the vehicle acceleration's own part of `a_x`.
    pub accel_filter: StateSpace,
    /// Every mode's system, dense in the padded layout, for contact changes inside a piece.
    pub events: Locator<PADDED>,
    /// The screen for contact changes hidden inside a piece.
    pub screen: ContactScreen,
    /// The hand-arm chain's systems (`docs/model.md#hand-arm`).
    pub hands: ChainPlant,
}

impl Plant {
    /// Builds the plant; the parameters must have been validated.
    pub fn new(params: &Params) -> Self {
        let mech = Mechanics::new(params);
        let systems = ContactMode::ALL.map(|m| coupled_system(&mech, m));
        let mut start = MECH;
        let filters = FILTERS
            .iter()
            .map(|&(w, _)| {
                let ss = state_space(w);
                let block = FilterBlock {
                    start,
                    c: ss.c.iter().copied().collect(),
                };
                start += ss.a.nrows();
                block
            })
            .collect::<Vec<_>>();
        let channel_weights = CHANNELS.map(|(site, axis)| {
            let point = match site {
                Site::Feet => params.feet,
                Site::Seat => params.seat,
            };
            filter_weights(params, point, axis)
        });
        let accel_filter = state_space(Weighting::Wd);
        assert_eq!(accel_filter.a.nrows(), WD_ORDER, "order of Wd");
        let accel_column = coupled_accel_column(&mech);
        let index = padded_index(&filters);
        let events = Locator::new(
            systems
                .each_ref()
                .map(|s| DenseSystem::new(s, &accel_column, &index)),
            &mech,
        );
        let screen = ContactScreen::new(&mech, &accel_column.as_slice()[..MECH]);
        Plant {
            events,
            screen,
            accel_column,
            hands: ChainPlant::new(&mech, params),
            accel_filter,
            params: params.clone(),
            mech,
            systems,
            filters,
            channel_weights,
        }
    }

    /// The coupled continuous system in `mode`.
    pub fn system(&self, mode: ContactMode) -> &LinearSystem {
        &self.systems[mode.index()]
    }

    /// Size of the coupled state.
    pub fn states(&self) -> usize {
        self.systems[0].a.nrows()
    }

    /// Which tyres push on the road in a state (always both for the linear model).
    #[inline(always)]
    pub fn contact_mode(&self, x: &[f64], road: &RoadSample) -> ContactMode {
        if !self.params.tire_liftoff {
            return ContactMode::BOTH;
        }
        let (front, rear) = self.mech.contact_forces(&x[0..3], &x[3..MECH], road);
        ContactMode::new(front > 0.0, rear > 0.0)
    }

    /// Coupled state of static equilibrium: positions on the road, everything else at rest.
    pub fn equilibrium_state(
        &self,
        road_front: f64,
        road_rear: f64,
    ) -> Result<DVector<f64>, String> {
        let q = self
            .mech
            .equilibrium(road_front, road_rear)
            .ok_or("the parameters give no static equilibrium (singular stiffness matrix)")?;
        let mut x = DVector::zeros(self.states());
        x.rows_mut(0, 3).copy_from(&q);
        Ok(x)
    }
}

/// Where each state of the coupled system sits in the padded layout.
fn padded_index(filters: &[FilterBlock]) -> Vec<usize> {
    let mut index: Vec<usize> = (0..MECH).collect();
    for (b, f) in filters.iter().enumerate() {
        index.extend((0..f.c.len()).map(|i| block_start(b) + i));
    }
    index
}
