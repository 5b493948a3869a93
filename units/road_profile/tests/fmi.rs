//! road_profile through its exported FMI functions and its spline against independent
//! results: the profile read from a resource, scaled, flat beyond the ends; states saved and
//! serialized; the checked-in model description current.

use std::ffi::CString;
use std::ptr::null_mut;

use escooter::fmi2::ffi::*;
use road_profile::fmi2_exports::*;
use road_profile::spline::Spline;
use road_profile::variables::{model_description, DISTANCE_VR, ROAD_HEIGHT_VR, ROAD_SLOPE_VR};

struct Unit {
    c: fmi2Component,
    _f: Box<fmi2CallbackFunctions>,
    _dir: tempfile::TempDir,
}

/// An instance whose resources folder holds `profile.csv` with `text`.
fn unit(text: &str) -> Unit {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("profile.csv"), text).unwrap();
    let f = Box::new(fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: null_mut(),
    });
    let guid = CString::new(road_profile::variables::guid()).unwrap();
    let uri = CString::new(format!("file://{}", dir.path().display())).unwrap();
    let c = unsafe {
        fmi2Instantiate(
            c"road".as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            uri.as_ptr(),
            &*f,
            fmi2False,
            fmi2False,
        )
    };
    assert!(!c.is_null());
    let file = c"profile.csv".as_ptr();
    assert_eq!(unsafe { fmi2SetString(c, &1, 1, &file) }, fmi2OK);
    Unit {
        c,
        _f: f,
        _dir: dir,
    }
}

impl Unit {
    fn set(&self, vr: u32, v: f64) -> fmi2Status {
        unsafe { fmi2SetReal(self.c, &vr, 1, &v) }
    }
    fn get(&self, vr: u32) -> f64 {
        let mut v = f64::NAN;
        assert_eq!(unsafe { fmi2GetReal(self.c, &vr, 1, &mut v) }, fmi2OK);
        v
    }
    fn start(&self) -> fmi2Status {
        unsafe {
            assert_eq!(fmi2EnterInitializationMode(self.c), fmi2OK);
            fmi2ExitInitializationMode(self.c)
        }
    }
    fn at(&self, s: f64) -> (f64, f64) {
        assert_eq!(self.set(DISTANCE_VR, s), fmi2OK);
        (self.get(ROAD_HEIGHT_VR), self.get(ROAD_SLOPE_VR))
    }
}

impl Drop for Unit {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) }
    }
}

#[test]
fn linear_profiles_are_reproduced_and_flat_beyond_the_ends() {
    // A natural cubic spline through points on a line is that line.
    let u = unit("distance,height\n0,0.01\n1,0.03\n3,0.07\n3.5,0.08\n");
    assert_eq!(u.set(2, 2.0), fmi2OK, "profile.scale");
    assert_eq!(u.start(), fmi2OK);
    for s in [0.0, 0.5, 1.0, 2.2, 3.25, 3.5] {
        let (h, slope) = u.at(s);
        assert!((h - 2.0 * (0.01 + 0.02 * s)).abs() < 1e-15, "{s}: {h}");
        assert!(
            (slope - 0.04).abs() < 1e-14 || s == 0.0 || s == 3.5,
            "{s}: {slope}"
        );
    }
    assert_eq!(u.at(-1.0), (0.02, 0.0));
    assert_eq!(u.at(10.0), (0.16, 0.0));
}

/// The natural spline through three points, solved by hand: x = 0, 1, 2, y = 0, 1, 0 gives
/// m1 = -3 (4 m1 = 6 (-1 - 1)), so on [0, 1] y = 1.5 s - 0.5 s^3, y' = 1.5 - 1.5 s^2.
#[test]
fn three_point_spline_by_hand() {
    let u = unit("0,0\n1,1\n2,0\n");
    assert_eq!(u.start(), fmi2OK);
    for s in [0.25, 0.5, 0.9] {
        let (h, slope) = u.at(s);
        assert!((h - (1.5 * s - 0.5 * s * s * s)).abs() < 1e-15, "{s}");
        assert!((slope - (1.5 - 1.5 * s * s)).abs() < 1e-14, "{s}");
        // Symmetric about x = 1.
        let (h2, slope2) = u.at(2.0 - s);
        assert!((h2 - h).abs() < 1e-15 && (slope2 + slope).abs() < 1e-14);
    }
}

#[test]
fn sampled_sine_is_followed_smoothly() {
    // 20 samples a wavelength: the spline's height is within 1e-4 of the sine (the error of
    // a cubic spline is O((k h)^4)), and its slope is continuous across the samples.
    let k = std::f64::consts::TAU;
    let x: Vec<f64> = (0..=200).map(|i| i as f64 * 0.05).collect();
    let y: Vec<f64> = x.iter().map(|s| (k * s).sin()).collect();
    let spline = Spline::new(x, y).unwrap();
    for i in 40..160 {
        let s = i as f64 * 0.05 + 0.013;
        let (h, slope) = spline.eval(s);
        assert!((h - (k * s).sin()).abs() < 1e-4, "{s}");
        assert!((slope - k * (k * s).cos()).abs() < 2e-3 * k, "{s}");
        let knot = i as f64 * 0.05;
        let (l, r) = (spline.eval(knot - 1e-9).1, spline.eval(knot + 1e-9).1);
        assert!((l - r).abs() < 1e-6, "slope jumps at {knot}");
    }
}

#[test]
fn bad_profiles_are_refused() {
    let u = unit("0,0\n");
    assert_eq!(u.start(), fmi2Error, "one row");
    let u = unit("0,0\n1,1\n");
    assert_eq!(u.set(2, f64::NAN), fmi2Discard);
    let none = c"missing.csv".as_ptr();
    assert_eq!(unsafe { fmi2SetString(u.c, &1, 1, &none) }, fmi2OK);
    assert_eq!(u.start(), fmi2Error, "no such resource");
    assert_eq!(u.set(ROAD_HEIGHT_VR, 1.0), fmi2Error, "an output");
}

#[test]
fn states_are_saved_restored_and_serialized() {
    let u = unit("0,0\n1,1\n2,0\n3,2\n");
    assert_eq!(u.start(), fmi2OK);
    let at = u.at(1.7);
    let mut s: fmi2FMUstate = null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(u.c, &mut s) }, fmi2OK);
    u.at(0.2);
    assert_eq!(unsafe { fmi2SetFMUstate(u.c, s) }, fmi2OK);
    assert_eq!((u.get(ROAD_HEIGHT_VR), u.get(ROAD_SLOPE_VR)), at);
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
    // A fresh instance whose own resource differs takes the saved profile.
    let v = unit("0,5\n1,5\n");
    let mut t: fmi2FMUstate = null_mut();
    assert_eq!(
        unsafe { fmi2DeSerializeFMUstate(v.c, bytes.as_ptr(), size, &mut t) },
        fmi2OK
    );
    assert_eq!(unsafe { fmi2SetFMUstate(v.c, t) }, fmi2OK);
    assert_eq!((v.get(ROAD_HEIGHT_VR), v.get(ROAD_SLOPE_VR)), at);
    unsafe {
        assert_eq!(fmi2FreeFMUstate(u.c, &mut s), fmi2OK);
        assert_eq!(fmi2FreeFMUstate(v.c, &mut t), fmi2OK);
    }
}

#[test]
fn checked_in_model_description_is_current() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../modelDescription/road_profile.xml"
    );
    let checked_in = std::fs::read_to_string(path).unwrap();
    assert!(
        checked_in == model_description(),
        "modelDescription/road_profile.xml is stale: run tools/build-fmu"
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
    assert_eq!(tool, concat!("road_profile ", env!("CARGO_PKG_VERSION")));
    // The scooter's generator names itself; this unit's description must not borrow it.
    assert!(!tool.contains("escooter"), "{tool}");
}
