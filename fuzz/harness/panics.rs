//! Any panic is a finding: libFuzzer's hook aborts on it even though the FMU would catch it.
//! Panics already reported can be tolerated so that a run explores past them: their messages,
//! separated by `|`, in `ESCOOTER_FUZZ_TOLERATE` (the FMU still catches them and returns
//! fmi2Error, leaving the instance in its Error state).

use std::sync::Once;

pub fn tolerate_listed() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let tolerated: Vec<String> = std::env::var("ESCOOTER_FUZZ_TOLERATE")
            .unwrap_or_default()
            .split('|')
            .filter(|s| !s.is_empty())
            .map(str::to_string)
            .collect();
        if tolerated.is_empty() {
            return;
        }
        let abort = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            let text = info.to_string();
            if !tolerated.iter().any(|t| text.contains(t.as_str())) {
                abort(info);
            }
        }));
    });
}
