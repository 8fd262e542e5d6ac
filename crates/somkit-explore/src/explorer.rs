//! What a page shows, as a checked builder: the map and its data, and what is known about
//! the samples (labels, feature names, whether they are images) and the run (its history).

use serde::Serialize;
use somkit::{Samples, Som};

use crate::analysis;
use crate::error::{ExploreError, Result};
use crate::page;

/// How a sample is drawn as a small picture: `width × height` pixels of `channels` values
/// (1 grey, 3 RGB), row-major, pixel by pixel.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct ImageShape {
    /// Width in pixels.
    pub width: usize,
    /// Height in pixels.
    pub height: usize,
    /// Values per pixel: 1 (grey) or 3 (red, green, blue).
    pub channels: usize,
}

impl ImageShape {
    /// Grey images of `width × height` pixels.
    pub fn grey(width: usize, height: usize) -> Self {
        ImageShape {
            width,
            height,
            channels: 1,
        }
    }

    /// Colour images of `width × height` pixels, three values (red, green, blue) each.
    pub fn rgb(width: usize, height: usize) -> Self {
        ImageShape {
            width,
            height,
            channels: 3,
        }
    }

    /// Values per image.
    pub fn values(&self) -> usize {
        self.width * self.height * self.channels
    }
}

/// A named curve of the run's history: (epoch, value) points.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Curve {
    /// What the curve measures ("quantization error").
    pub name: String,
    /// (epoch, value) points, in order.
    pub points: Vec<(f64, f64)>,
}

/// Builds the explorer page of a map and the samples it is shown with.
///
/// ```
/// use somkit::{Grid, Samples, Som};
/// use somkit_explore::Explorer;
/// let som = Som::new(Grid::hexagonal(2, 3)?, 1, vec![0.0, 1.0, 2.0, 3.0, 4.0, 5.0])?;
/// let values: Vec<f32> = (0..40).map(|i| i as f32 / 8.0).collect();
/// let data = Samples::new(&values, 1)?;
/// let labels: Vec<String> = (0..40).map(|i| if i < 20 { "low" } else { "high" }.into()).collect();
/// let page = Explorer::new(&som, &data).labels(&labels).title("a line").render()?;
/// assert!(page.html().starts_with("<!DOCTYPE html>"));
/// assert_eq!(page.facts().units, 6);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone)]
pub struct Explorer<'a> {
    pub(crate) som: &'a Som,
    pub(crate) data: &'a Samples<'a>,
    pub(crate) labels: Option<&'a [String]>,
    pub(crate) feature_names: Option<&'a [String]>,
    pub(crate) images: Option<ImageShape>,
    pub(crate) history: Vec<Curve>,
    pub(crate) title: String,
    pub(crate) neighbours: usize,
    pub(crate) rank_samples: usize,
    pub(crate) max_clusters: usize,
    pub(crate) chosen_up_to: usize,
    pub(crate) seed: u64,
}

impl<'a> Explorer<'a> {
    /// The page of `som` with `data` (which must have the map's dimension): no labels, no
    /// images, no history; trustworthiness for 10 neighbours on at most 2,000 samples;
    /// a cluster slider up to 30, opened at the k from 2 to 10 of lowest Davies–Bouldin
    /// index.
    pub fn new(som: &'a Som, data: &'a Samples<'a>) -> Self {
        Explorer {
            som,
            data,
            labels: None,
            feature_names: None,
            images: None,
            history: Vec::new(),
            title: "somkit map explorer".into(),
            neighbours: 10,
            rank_samples: 2000,
            max_clusters: 30,
            chosen_up_to: 10,
            seed: 0,
        }
    }

    /// One label per sample.
    pub fn labels(mut self, labels: &'a [String]) -> Self {
        self.labels = Some(labels);
        self
    }

    /// One name per feature (the component plane picker shows them).
    pub fn feature_names(mut self, names: &'a [String]) -> Self {
        self.feature_names = Some(names);
        self
    }

    /// Draws samples and codebook vectors as images of this shape.
    pub fn images(mut self, shape: ImageShape) -> Self {
        self.images = Some(shape);
        self
    }

    /// The run's per-epoch curves, drawn beside the measures.
    pub fn history(mut self, curves: Vec<Curve>) -> Self {
        self.history = curves;
        self
    }

    /// The page's title.
    pub fn title(mut self, title: impl Into<String>) -> Self {
        self.title = title.into();
        self
    }

    /// Neighbours k of trustworthiness and neighbourhood preservation (lowered to what
    /// a small data set allows, which the page says).
    pub fn neighbours(mut self, k: usize) -> Self {
        self.neighbours = k;
        self
    }

    /// Largest number of samples the two rank measures compare pairwise (their cost is
    /// quadratic); above it they use a seeded random subset of this size, which the page
    /// says.
    pub fn rank_samples(mut self, samples: usize) -> Self {
        self.rank_samples = samples;
        self
    }

    /// Largest number of clusters the page's slider offers (lowered to the units).
    pub fn max_clusters(mut self, k: usize) -> Self {
        self.max_clusters = k;
        self
    }

    /// Largest k the page may open with: it opens at the k from 2 to this (and to the
    /// slider's end) of lowest Davies–Bouldin index.
    pub fn davies_bouldin_up_to(mut self, k: usize) -> Self {
        self.chosen_up_to = k;
        self
    }

    /// Seed of the rank measures' subset.
    pub fn seed(mut self, seed: u64) -> Self {
        self.seed = seed;
        self
    }

    /// Checks every input, then computes what the page shows and writes it.
    pub fn render(&self) -> Result<Page> {
        self.check()?;
        let data = analysis::analyse(self)?;
        let html = page::html(&self.title, &data.json)?;
        Ok(Page {
            facts: PageFacts {
                units: self.som.units(),
                samples: self.data.len(),
                clusters: data.clusters,
                bytes: html.len(),
            },
            html,
        })
    }

    fn check(&self) -> Result<()> {
        let (n, dim) = (self.data.len(), self.data.dim());
        if dim != self.som.dim() {
            return Err(somkit::SomError::DimensionMismatch {
                what: "data",
                expected: self.som.dim(),
                found: dim,
            }
            .into());
        }
        check_len("labels", self.labels.map(<[String]>::len), n)?;
        check_len(
            "feature names",
            self.feature_names.map(<[String]>::len),
            dim,
        )?;
        if let Some(shape) = self.images {
            if shape.values() != dim || !matches!(shape.channels, 1 | 3) {
                return Err(ExploreError::ImageShape {
                    width: shape.width,
                    height: shape.height,
                    channels: shape.channels,
                    dim,
                });
            }
        }
        for curve in &self.history {
            if let Some(index) = curve
                .points
                .iter()
                .position(|(x, y)| !x.is_finite() || !y.is_finite())
            {
                return Err(ExploreError::NonFiniteHistory {
                    name: curve.name.clone(),
                    index,
                });
            }
        }
        positive("neighbours", self.neighbours)?;
        positive("rank samples", self.rank_samples)?;
        positive("max clusters", self.max_clusters)?;
        positive("Davies-Bouldin range", self.chosen_up_to)
    }
}

fn check_len(what: &'static str, found: Option<usize>, expected: usize) -> Result<()> {
    match found {
        Some(found) if found != expected => Err(ExploreError::LengthMismatch {
            what,
            expected,
            found,
        }),
        _ => Ok(()),
    }
}

fn positive(what: &'static str, value: usize) -> Result<()> {
    if value == 0 {
        return Err(ExploreError::InvalidOption {
            what,
            reason: "must be at least 1".into(),
        });
    }
    Ok(())
}

/// A finished page.
#[derive(Debug, Clone, PartialEq)]
pub struct Page {
    html: String,
    facts: PageFacts,
}

impl Page {
    /// The whole page: one HTML file with its script, style and data inline.
    pub fn html(&self) -> &str {
        &self.html
    }

    /// The page, consumed.
    pub fn into_html(self) -> String {
        self.html
    }

    /// What the page holds.
    pub fn facts(&self) -> &PageFacts {
        &self.facts
    }
}

/// What a page holds, for the caller's summary.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct PageFacts {
    /// Units of the map.
    pub units: usize,
    /// Samples shown.
    pub samples: usize,
    /// Clusters the page opens with (chosen by the Davies–Bouldin index).
    pub clusters: usize,
    /// Size of the HTML in bytes.
    pub bytes: usize,
}
