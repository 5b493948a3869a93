//! Messages of the shared FMI 2.0 plumbing in FMI 3.0 terms: what an FMI 3.0 master is told
//! names the functions it calls.

use std::borrow::Cow;

/// FMI 2.0 names whose FMI 3.0 counterpart is not the same name with `fmi3`.
const RENAMED: &[(&str, &str)] = &[
    ("fmi2SetupExperiment", "fmi3EnterInitializationMode"),
    ("fmi2Instantiate", "fmi3InstantiateCoSimulation"),
    ("fmi2GetReal", "fmi3GetFloat64"),
    ("fmi2SetReal", "fmi3SetFloat64"),
    ("fmi2GetInteger", "fmi3GetInt32"),
    ("fmi2SetInteger", "fmi3SetInt32"),
    ("fmi2GetFMUstate", "fmi3GetFMUState"),
    ("fmi2SetFMUstate", "fmi3SetFMUState"),
    ("fmi2FreeFMUstate", "fmi3FreeFMUState"),
    ("fmi2SerializedFMUstateSize", "fmi3SerializedFMUStateSize"),
    ("fmi2SerializeFMUstate", "fmi3SerializeFMUState"),
    ("fmi2DeSerializeFMUstate", "fmi3DeserializeFMUState"),
    ("fmi2NewDiscreteStates", "fmi3UpdateDiscreteStates"),
    ("fmi2GetDerivatives", "fmi3GetContinuousStateDerivatives"),
    ("fmi2EventInfo", "fmi3UpdateDiscreteStates output"),
    ("fmi2CoSimulation", "Co-Simulation"),
    ("fmi2ModelExchange", "Model Exchange"),
];

/// `message` with every FMI 2.0 name (`fmi2...`, `FMI 2.0`, `FMUstate`) in FMI 3.0 terms.
pub fn in_fmi3_terms(message: &str) -> Cow<'_, str> {
    if !(message.contains("fmi2") || message.contains("FMI 2.0") || message.contains("FMUstate")) {
        return Cow::Borrowed(message);
    }
    Cow::Owned(
        fmi3_names(message)
            .replace("FMI 2.0", "FMI 3.0")
            .replace("FMUstate", "FMUState"),
    )
}

/// `text` with every `fmi2...` function, type or constant name replaced by its FMI 3.0
/// counterpart.
pub fn fmi3_names(text: &str) -> Cow<'_, str> {
    if !text.contains("fmi2") {
        return Cow::Borrowed(text);
    }
    let mut out = String::with_capacity(text.len() + 16);
    let mut rest = text;
    while let Some(at) = rest.find("fmi2") {
        out.push_str(&rest[..at]);
        let tail = &rest[at..];
        let len = tail
            .char_indices()
            .find(|(_, c)| !c.is_ascii_alphanumeric())
            .map_or(tail.len(), |(i, _)| i);
        let name = &tail[..len];
        match RENAMED.iter().find(|(old, _)| *old == name) {
            Some((_, new)) => out.push_str(new),
            None => {
                out.push_str("fmi3");
                out.push_str(&name[4..]);
            }
        }
        rest = &tail[len..];
    }
    out.push_str(rest);
    Cow::Owned(out)
}

#[cfg(test)]
mod tests {
    use super::in_fmi3_terms;

    #[test]
    fn fmi2_names_become_fmi3_names() {
        assert_eq!(
            in_fmi3_terms("tire.k can only be set before fmi2ExitInitializationMode"),
            "tire.k can only be set before fmi3ExitInitializationMode"
        );
        assert_eq!(
            in_fmi3_terms("the stop time 2 s set in fmi2SetupExperiment"),
            "the stop time 2 s set in fmi3EnterInitializationMode"
        );
        assert_eq!(
            in_fmi3_terms("see fmi2SerializedFMUstateSize, fmi2SetReal."),
            "see fmi3SerializedFMUStateSize, fmi3SetFloat64."
        );
        assert_eq!(in_fmi3_terms("no change"), "no change");
    }
}
