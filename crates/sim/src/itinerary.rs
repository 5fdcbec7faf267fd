//! What a person really does over the day: a list of stays (region, time window, activity,
//! the kind of object they stay near). Times are minutes since midnight.

use serde::{Deserialize, Serialize};

/// One stay of a person's true itinerary.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Stay {
    /// Region id where they are.
    pub region: String,
    /// Start, minutes since midnight.
    pub from: u32,
    /// End (exclusive), minutes since midnight.
    pub to: u32,
    /// What they do there ("surgery", "lunch").
    #[serde(default)]
    pub activity: String,
    /// Object label they stay near ("bed", "desk"), if any.
    #[serde(default)]
    pub near: Option<String>,
}

/// A person's stays, in time order.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(transparent)]
pub struct Itinerary(pub Vec<Stay>);

impl Itinerary {
    /// Checks order and windows; the message names the stay.
    pub fn validate(&self) -> Result<(), String> {
        for (i, s) in self.0.iter().enumerate() {
            if s.to <= s.from {
                return Err(format!(
                    "stay {i} ({}) ends at {} before it starts at {}",
                    s.region,
                    clock(s.to),
                    clock(s.from)
                ));
            }
            if i > 0 && s.from < self.0[i - 1].to {
                return Err(format!(
                    "stay {i} ({}) starts at {} before stay {} ends at {}",
                    s.region,
                    clock(s.from),
                    i - 1,
                    clock(self.0[i - 1].to)
                ));
            }
        }
        Ok(())
    }

    /// Index of the stay in force at `minute` (the last one that started), if any.
    ///
    /// ```
    /// use mllm_search_sim::itinerary::{Itinerary, Stay};
    /// let it = Itinerary(vec![
    ///     Stay { region: "ward".into(), from: 480, to: 570, activity: "rounds".into(), near: Some("bed".into()) },
    ///     Stay { region: "or".into(), from: 600, to: 720, activity: "surgery".into(), near: None },
    /// ]);
    /// assert_eq!(it.stay_at(500.0), Some(0));
    /// assert_eq!(it.stay_at(580.0), Some(0)); // between stays: still heading on from the last
    /// assert_eq!(it.stay_at(650.0), Some(1));
    /// assert_eq!(it.stay_at(400.0), None);
    /// ```
    pub fn stay_at(&self, minute: f64) -> Option<usize> {
        self.0.iter().rposition(|s| s.from as f64 <= minute)
    }
}

/// "HH:MM" of minutes since midnight.
pub fn clock(minutes: u32) -> String {
    format!("{:02}:{:02}", minutes / 60, minutes % 60)
}
