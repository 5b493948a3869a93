//! drive_cycle through its exported FMI functions: the lifecycle, outputs against hand-computed
//! values, misuse refused, FMU states saved, restored and serialized, the checked-in model
//! description current.

use std::ffi::{CStr, CString};
use std::ptr::{null, null_mut};

use drive_cycle::fmi2_exports::*;
use drive_cycle::variables::{model_description, ACCELERATION_VR, DISTANCE_VR, SPEED_VR};
use escooter::fmi2::ffi::*;

fn callbacks() -> Box<fmi2CallbackFunctions> {
    Box::new(fmi2CallbackFunctions {
        // The plumbing logs through the master's callback only when there is one.
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: null_mut(),
    })
}

struct Unit {
    c: fmi2Component,
    _f: Box<fmi2CallbackFunctions>,
}

impl Unit {
    fn new(resources: Option<&str>) -> Unit {
        let f = callbacks();
        let guid = CString::new(drive_cycle::variables::guid()).unwrap();
        let uri = resources.map(|r| CString::new(r).unwrap());
        let c = unsafe {
            fmi2Instantiate(
                c"cycle".as_ptr(),
                fmi2CoSimulation,
                guid.as_ptr(),
                uri.as_ref().map_or(null(), |u| u.as_ptr()),
                &*f,
                fmi2False,
                fmi2False,
            )
        };
        assert!(!c.is_null());
        Unit { c, _f: f }
    }
    fn set(&self, vr: u32, v: f64) -> fmi2Status {
        unsafe { fmi2SetReal(self.c, &vr, 1, &v) }
    }
    fn get(&self, vr: u32) -> f64 {
        let mut v = f64::NAN;
        assert_eq!(unsafe { fmi2GetReal(self.c, &vr, 1, &mut v) }, fmi2OK);
        v
    }
    fn start(&self) {
        unsafe {
            assert_eq!(fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
            assert_eq!(fmi2EnterInitializationMode(self.c), fmi2OK);
            assert_eq!(fmi2ExitInitializationMode(self.c), fmi2OK);
        }
    }
    fn step_to(&self, t: f64) {
        let now = {
            let mut v = 0.0;
            unsafe { fmi2GetRealStatus(self.c, fmi2LastSuccessfulTime, &mut v) };
            v
        };
        assert_eq!(
            unsafe { fmi2DoStep(self.c, now, t - now, fmi2True) },
            fmi2OK
        );
    }
    /// (speed, acceleration, distance)
    fn sample(&self) -> [f64; 3] {
        [
            self.get(SPEED_VR),
            self.get(ACCELERATION_VR),
            self.get(DISTANCE_VR),
        ]
    }
}

impl Drop for Unit {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) }
    }
}

fn close(a: [f64; 3], b: [f64; 3]) {
    for k in 0..3 {
        assert!(
            (a[k] - b[k]).abs() <= 1e-9 * b[k].abs().max(1.0),
            "{a:?} != {b:?}"
        );
    }
}

/// v = 5 m/s, a = 1, braking 2.5, 3 s standing, 100 m cruise, 4 s stop: corners at
/// t = 3, 8, 28, 30 s, period 34 s, 117.5 m a trip (12.5 + 100 + 5).
fn short_trip(u: &Unit, repeat: bool) {
    for (vr, v) in [(1, 5.0), (2, 1.0), (3, 2.5), (4, 3.0), (5, 100.0), (6, 4.0)] {
        assert_eq!(u.set(vr, v), fmi2OK);
    }
    let r = repeat as fmi2Boolean;
    assert_eq!(unsafe { fmi2SetBoolean(u.c, &7, 1, &r) }, fmi2OK);
}

#[test]
fn trip_by_hand() {
    let u = Unit::new(None);
    short_trip(&u, true);
    u.start();
    close(u.sample(), [0.0, 0.0, 0.0]);
    let cases = [
        (1.0, [0.0, 0.0, 0.0]),
        (5.0, [2.0, 1.0, 2.0]),
        (10.0, [5.0, 0.0, 22.5]),
        (29.0, [2.5, -2.5, 116.25]),
        (31.0, [0.0, 0.0, 117.5]),
        // Second lap: 2 s into the acceleration.
        (39.0, [2.0, 1.0, 119.5]),
        (34.0 * 10.0 + 10.0, [5.0, 0.0, 1175.0 + 22.5]),
    ];
    for (t, want) in cases {
        u.step_to(t);
        close(u.sample(), want);
    }
}

#[test]
fn defaults_stop_after_the_trip() {
    let u = Unit::new(None);
    u.start();
    let v = 20.0 / 3.6;
    let stop = v / 1.0 + 2000.0 / v + v / 3.0;
    u.step_to(stop + 100.0);
    close(u.sample(), [0.0, 0.0, v * v / 2.0 + 2000.0 + v * v / 6.0]);
}

#[test]
fn distance_is_the_integral_of_speed() {
    // An independent check of the closed form: a fine trapezoid rule over the speed output.
    let u = Unit::new(None);
    short_trip(&u, true);
    u.start();
    let dt = 1e-3;
    let (mut integral, mut last) = (0.0, u.get(SPEED_VR));
    for k in 1..=40_000 {
        u.step_to(k as f64 * dt);
        let v = u.get(SPEED_VR);
        integral += 0.5 * (last + v) * dt;
        last = v;
    }
    assert!((integral - u.get(DISTANCE_VR)).abs() < 1e-5, "{integral}");
}

#[test]
fn recorded_cycle_is_interpolated() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("c.csv"),
        "time,speed\n0,0\n10,5\n20,5\n24,1\n",
    )
    .unwrap();
    let u = Unit::new(Some(&format!("file://{}", dir.path().display())));
    let file = c"c.csv".as_ptr();
    assert_eq!(unsafe { fmi2SetString(u.c, &8, 1, &file) }, fmi2OK);
    u.start();
    let mut back: fmi2String = null();
    assert_eq!(unsafe { fmi2GetString(u.c, &8, 1, &mut back) }, fmi2OK);
    assert_eq!(unsafe { CStr::from_ptr(back) }, c"c.csv");
    let cases = [
        (4.0, [2.0, 0.5, 4.0]),
        (15.0, [5.0, 0.0, 25.0 + 25.0]),
        (22.0, [3.0, -1.0, 75.0 + 8.0]),
        // Held beyond the end: 1 m/s.
        (30.0, [1.0, 0.0, 75.0 + 12.0 + 6.0]),
    ];
    for (t, want) in cases {
        u.step_to(t);
        close(u.sample(), want);
    }
}

#[test]
fn misuse_is_refused() {
    let u = Unit::new(None);
    // Not yet initialised: no step.
    assert_eq!(unsafe { fmi2DoStep(u.c, 0.0, 1.0, fmi2True) }, fmi2Error);
    assert_eq!(u.set(1, -1.0), fmi2Discard, "below the declared minimum");
    assert_eq!(u.set(SPEED_VR, 1.0), fmi2Error, "an output");
    assert_eq!(u.set(999, 1.0), fmi2Error, "unknown value reference");
    assert_eq!(u.set(1, 0.0), fmi2OK);
    unsafe {
        assert_eq!(fmi2EnterInitializationMode(u.c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(u.c), fmi2Error, "v_cruise = 0");
    }
    let u = Unit::new(None);
    u.start();
    assert_eq!(u.set(1, 3.0), fmi2Error, "fixed after initialisation");
    assert_eq!(
        unsafe { fmi2DoStep(u.c, 5.0, 1.0, fmi2True) },
        fmi2Error,
        "wrong time"
    );
    assert_eq!(unsafe { fmi2DoStep(u.c, 0.0, -1.0, fmi2True) }, fmi2Error);
    assert_eq!(
        unsafe { fmi2GetReal(u.c, &SPEED_VR, 1, null_mut()) },
        fmi2Error
    );
    assert_eq!(
        unsafe { fmi2DoStep(null_mut(), 0.0, 1.0, fmi2True) },
        fmi2Error
    );
    let missing = Unit::new(Some("file:///nonexistent"));
    let file = c"none.csv".as_ptr();
    assert_eq!(unsafe { fmi2SetString(missing.c, &8, 1, &file) }, fmi2OK);
    unsafe {
        assert_eq!(fmi2EnterInitializationMode(missing.c), fmi2OK);
        assert_eq!(
            fmi2ExitInitializationMode(missing.c),
            fmi2Error,
            "no such file"
        );
    }
    let bad_guid = unsafe {
        fmi2Instantiate(
            c"x".as_ptr(),
            fmi2CoSimulation,
            c"{0}".as_ptr(),
            null(),
            &*callbacks(),
            0,
            0,
        )
    };
    assert!(bad_guid.is_null());
}

#[test]
fn states_are_saved_restored_and_serialized() {
    let u = Unit::new(None);
    short_trip(&u, false);
    u.start();
    u.step_to(5.0);
    let mut s: fmi2FMUstate = null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(u.c, &mut s) }, fmi2OK);
    let at5 = u.sample();
    u.step_to(20.0);
    assert_eq!(unsafe { fmi2SetFMUstate(u.c, s) }, fmi2OK);
    close(u.sample(), at5);
    let mut size = 0;
    assert_eq!(
        unsafe { fmi2SerializedFMUstateSize(u.c, s, &mut size) },
        fmi2OK
    );
    let mut bytes = vec![0 as fmi2Byte; size];
    assert_eq!(
        unsafe { fmi2SerializeFMUstate(u.c, s, bytes.as_mut_ptr(), size) },
        fmi2OK
    );
    // Into a fresh instance: same time, same outputs, and it steps on.
    let v = Unit::new(None);
    let mut t: fmi2FMUstate = null_mut();
    assert_eq!(
        unsafe { fmi2DeSerializeFMUstate(v.c, bytes.as_ptr(), size, &mut t) },
        fmi2OK
    );
    assert_eq!(unsafe { fmi2SetFMUstate(v.c, t) }, fmi2OK);
    close(v.sample(), at5);
    v.step_to(10.0);
    close(v.sample(), [5.0, 0.0, 22.5]);
    bytes[size / 2] ^= 1;
    let mut w: fmi2FMUstate = null_mut();
    assert_eq!(
        unsafe { fmi2DeSerializeFMUstate(v.c, bytes.as_ptr(), size, &mut w) },
        fmi2Error
    );
    unsafe {
        assert_eq!(fmi2FreeFMUstate(u.c, &mut s), fmi2OK);
        assert_eq!(fmi2FreeFMUstate(v.c, &mut t), fmi2OK);
    }
    assert!(s.is_null() && t.is_null());
}

#[test]
fn checked_in_model_description_is_current() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../modelDescription/drive_cycle.xml"
    );
    let checked_in = std::fs::read_to_string(path).unwrap();
    assert!(
        checked_in == model_description(),
        "modelDescription/drive_cycle.xml is stale: run tools/build-fmu"
    );
}

/// The value of `attribute` on the root element.
fn root_attribute(xml: &str, attribute: &str) -> String {
    let key = format!(" {attribute}=\"");
    let start = xml.find(&key).expect("attribute present") + key.len();
    xml[start..start + xml[start..].find('"').unwrap()].to_string()
}

#[test]
fn generation_tool_is_this_unit() {
    let xml = model_description();
    let tool = root_attribute(&xml, "generationTool");
    assert_eq!(tool, concat!("drive_cycle ", env!("CARGO_PKG_VERSION")));
    // The scooter's generator names itself; this unit's description must not borrow it.
    assert!(!tool.contains("escooter"), "{tool}");
}
