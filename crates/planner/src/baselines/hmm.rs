//! HMM-based planner (after the Casper robot of [3]): the hidden state is the person's region.
//! Between decisions the belief is predicted with the transition model T = s I + (1 - s) 1 pi^T
//! (stay with probability s, else move to a region drawn from the current user-location PDF
//! pi); after a region is searched without seeing the person, that region's belief is scaled by
//! (1 - p_detect) (a negative observation) and the belief renormalised. The robot searches the
//! most likely region.

/// The belief over regions.
#[derive(Clone, Debug, PartialEq)]
pub struct HmmFilter {
    /// P(person in region i), sums to 1.
    pub belief: Vec<f64>,
}

/// Renormalises in place; uniform when everything vanished.
fn normalise(v: &mut [f64]) {
    let total: f64 = v.iter().sum();
    if total > 1e-12 {
        v.iter_mut().for_each(|x| *x /= total);
    } else {
        let n = v.len().max(1) as f64;
        v.iter_mut().for_each(|x| *x = 1.0 / n);
    }
}

impl HmmFilter {
    /// Starts from the prior (normalised).
    ///
    /// ```
    /// use mllm_search_planner::baselines::hmm::HmmFilter;
    /// let f = HmmFilter::new(&[2.0, 1.0, 1.0]);
    /// assert_eq!(f.most_likely(&[0.0; 3]), 0);
    /// ```
    pub fn new(prior: &[f64]) -> HmmFilter {
        let mut belief = prior.to_vec();
        normalise(&mut belief);
        HmmFilter { belief }
    }

    /// Prediction step with T = s I + (1 - s) 1 pi^T.
    ///
    /// ```
    /// use mllm_search_planner::baselines::hmm::HmmFilter;
    /// let mut f = HmmFilter::new(&[1.0, 0.0]);
    /// f.predict(&[0.0, 1.0], 0.5);
    /// assert!((f.belief[0] - 0.5).abs() < 1e-12);
    /// ```
    pub fn predict(&mut self, pi: &[f64], stay: f64) {
        let mut p = pi.to_vec();
        normalise(&mut p);
        let s = stay.clamp(0.0, 1.0);
        for (b, q) in self.belief.iter_mut().zip(&p) {
            *b = s * *b + (1.0 - s) * q;
        }
        normalise(&mut self.belief);
    }

    /// Update after searching `region` without seeing the person.
    ///
    /// ```
    /// use mllm_search_planner::baselines::hmm::HmmFilter;
    /// let mut f = HmmFilter::new(&[0.5, 0.5]);
    /// f.observe_absent(0, 0.9);
    /// assert!(f.belief[1] > 0.9);
    /// ```
    pub fn observe_absent(&mut self, region: usize, p_detect: f64) {
        if let Some(b) = self.belief.get_mut(region) {
            *b *= 1.0 - p_detect.clamp(0.0, 1.0);
        }
        normalise(&mut self.belief);
    }

    /// The region with the highest belief; ties go to the nearer (by `distance`), then the
    /// first.
    pub fn most_likely(&self, distance: &[f64]) -> usize {
        let mut best = 0;
        for i in 1..self.belief.len() {
            let (a, b) = (self.belief[i], self.belief[best]);
            let closer = distance.get(i).unwrap_or(&0.0) < distance.get(best).unwrap_or(&0.0);
            if a > b + 1e-9 || ((a - b).abs() <= 1e-9 && closer) {
                best = i;
            }
        }
        best
    }
}
