//! `modelDescription/<id>.fmi3.xml`: what only a model's FMI 3.0 modelDescription has (the
//! event indicators, which FMI 3.0 names and FMI 2.0 only counts).

use super::fail;
use super::xml::Md;
use serde::Deserialize;
use std::path::Path;

/// `modelDescription/<model>.fmi3.xml` (none: nothing beyond the FMI 2.0 file).
#[derive(Deserialize, Default)]
pub(super) struct Fmi3Extensions {
    #[serde(rename = "EventIndicator", default)]
    event_indicators: Vec<EventIndicatorXml>,
}

#[derive(Deserialize)]
struct EventIndicatorXml {
    #[serde(rename = "@name")]
    name: String,
}

impl Fmi3Extensions {
    /// Reads `path` if it exists.
    pub(super) fn read(path: &Path) -> Fmi3Extensions {
        println!("cargo:rerun-if-changed={}", path.display());
        let Ok(xml) = std::fs::read_to_string(path) else {
            return Fmi3Extensions::default();
        };
        let at = path.display();
        quick_xml::de::from_str(&xml).unwrap_or_else(|e| fail(format!("{at}: {e}")))
    }
}

/// The value references of the event-indicator variables the extensions name (each a local
/// continuous Real), as many as numberOfEventIndicators says.
pub(super) fn event_indicators(md: &Md, ext: &Fmi3Extensions) -> Vec<u32> {
    let n = md.number_of_event_indicators.unwrap_or(0);
    if ext.event_indicators.len() != n {
        fail(format!(
            "numberOfEventIndicators = {n}, but <model>.fmi3.xml names {} EventIndicator",
            ext.event_indicators.len()
        ));
    }
    let vars = &md.model_variables.variables;
    ext.event_indicators
        .iter()
        .map(|EventIndicatorXml { name }| {
            let Some(v) = vars.iter().find(|v| v.name == *name) else {
                fail(format!("event indicator {name} is not a variable"));
            };
            let local = v.causality.as_deref().unwrap_or("local") == "local";
            let continuous = v.variability.as_deref().unwrap_or("continuous") == "continuous";
            if v.real.is_none() || !local || !continuous {
                fail(format!(
                    "{name}: an event indicator is a local continuous Real"
                ));
            }
            v.value_reference
        })
        .collect()
}
