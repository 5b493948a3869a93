//! The documentation page inside each archive is generated from `docs/` for that archive's FMI
//! version and interfaces: its title, its interfaces, the input semantics of `docs/inputs.md`,
//! the current contact method, and only its own dialect's function names. `docs/inputs.md`
//! carries the generated table of ranges.

use escooter::fmi2::documentation::{fill, page, ranges_markdown, title, Archive};

const TEMPLATE: &str = include_str!("../fmu/documentation/index.html");
const INPUTS: &str = include_str!("../docs/inputs.md");

fn both() -> [(Archive, String); 2] {
    [Archive::Fmi2, Archive::Fmi3].map(|a| (a, fill(a, TEMPLATE)))
}

#[test]
fn each_page_is_titled_with_its_version_and_both_interfaces() {
    for (archive, html) in both() {
        let version = archive.version();
        let heading = format!("FMI {version} Co-Simulation and Model Exchange");
        assert!(title(archive).ends_with(&heading));
        assert!(html.contains(&format!("<title>{}</title>", title(archive))));
        assert!(html.contains(&format!("<h1>{}</h1>", title(archive))));
        assert!(html.contains(archive.file()) && html.contains(archive.platform()));
        let other = match archive {
            Archive::Fmi2 => "FMI 3.0 Co-Simulation",
            Archive::Fmi3 => "FMI 2.0 Co-Simulation",
        };
        assert!(!html.contains(other), "{archive:?} page mentions {other}");
        assert!(
            !html.contains("<!--"),
            "markers left in the {archive:?} page"
        );
    }
}

#[test]
fn each_page_names_only_its_own_functions() {
    for (archive, html) in both() {
        let (own, other) = match archive {
            Archive::Fmi2 => ("fmi2DoStep", "fmi3"),
            Archive::Fmi3 => ("fmi3DoStep", "fmi2"),
        };
        assert!(html.contains(own), "{archive:?}");
        assert!(
            !html.contains(other),
            "{archive:?} page names {other} functions"
        );
    }
    let (_, fmi3) = &both()[1];
    assert!(
        !fmi3.contains("SetRealInputDerivatives"),
        "FMI 3.0 has none"
    );
    assert!(fmi3.contains("FMI 3.0 has no input derivatives"));
    assert!(fmi3.contains("fmi3EnterInitializationMode"));
}

/// The speed's semantics as `docs/inputs.md` states them (no page may say a speed without a
/// derivative is held as a value while it is an acceleration, as the old page did).
#[test]
fn each_page_states_the_input_semantics_of_docs_inputs() {
    for (archive, html) in both() {
        for phrase in [
            "<h3>Speed</h3>",
            "<h3>Road height</h3>",
            "<h3>Ranges</h3>",
            "<h3>Sampling a road input</h3>",
            "Before the first step, a speed is where the ride starts.",
            "Faster than <code>vehicle.a_max</code>, the rest is a jump the rider does not feel.",
            "The road behind the start is level at the initial <code>road_height</code>",
            "refused with Discard",
            "<td><code>vehicle.a_max</code></td><td>m/s2</td><td>0.1</td><td>100</td>",
        ] {
            assert!(html.contains(phrase), "{archive:?} page lacks {phrase:?}");
        }
        assert!(!html.contains("a new value without a derivative is held"));
        assert!(!html.contains("setting a new value without a derivative holds"));
    }
}

/// The contact method of `docs/model.md#contact-changes`: bisection to 1/256 of the step, the
/// change located as an event on the cell's exact solution, the screen (the old page: 1/64,
/// each piece in its own mode).
#[test]
fn each_page_describes_the_current_contact_method() {
    for (archive, html) in both() {
        for phrase in [
            "1/256 of the step",
            "located as an event",
            "screened",
            "state events",
        ] {
            assert!(html.contains(phrase), "{archive:?} page lacks {phrase:?}");
        }
        assert!(!html.contains("1/64"));
    }
    let model = include_str!("../docs/model.md");
    assert!(
        model.contains("down to 1/256\nof the piece")
            || model.contains("down to 1/256 of the piece")
    );
    assert!(model.contains("the change is located as an event"));
}

/// Every verdict says what duration it assumes.
#[test]
fn each_page_says_which_duration_each_verdict_assumes() {
    for (archive, html) in both() {
        for phrase in [
            "assumes nothing about duration",
            "the ride's own length",
            "<code>exposure.daily</code> per day",
        ] {
            assert!(html.contains(phrase), "{archive:?} page lacks {phrase:?}");
        }
    }
}

#[test]
fn docs_inputs_carries_the_generated_ranges() {
    assert!(
        INPUTS.contains(&ranges_markdown()),
        "docs/inputs.md's range table is stale: paste documentation::ranges_markdown()\n{}",
        ranges_markdown()
    );
    for (_, html) in both() {
        assert!(html.contains("<h2>Variables</h2>"));
    }
    assert!(page(Archive::Fmi2).contains("<td><code>speed</code></td>"));
}
