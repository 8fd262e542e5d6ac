//! Maps and data sets the tests share: the bundled MNIST and colours, and a CSV with a
//! label column, each on a map trained here (seeded).

use std::path::PathBuf;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use somkit::{Grid, Init, Record, Samples, Schedule, Som, Topology, TrainConfig};
use somkit_explore::{Curve, Explorer, ImageShape};
use somkit_io::csv::{self, CsvOptions};
use somkit_io::idx::{self, IdxOptions};

/// A data set and a map trained on it.
pub struct Case {
    pub name: &'static str,
    pub som: Som,
    pub values: Vec<f32>,
    pub dim: usize,
    pub labels: Option<Vec<String>>,
    pub images: Option<ImageShape>,
    pub history: Vec<Curve>,
}

impl Case {
    pub fn samples(&self) -> Samples<'_> {
        Samples::new(&self.values, self.dim).unwrap()
    }

    /// The page builder of this case, with labels and images when it has them.
    pub fn explorer<'a>(&'a self, samples: &'a Samples<'a>) -> Explorer<'a> {
        let mut e = Explorer::new(&self.som, samples)
            .title(self.name)
            .history(self.history.clone());
        if let Some(l) = &self.labels {
            e = e.labels(l);
        }
        if let Some(s) = self.images {
            e = e.images(s);
        }
        e
    }
}

pub fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// Trains `grid` on the data by batch training from a PCA start; records the QE curve.
fn train(grid: Grid, values: &[f32], dim: usize, epochs: usize, sigma0: f64) -> (Som, Vec<Curve>) {
    let data = Samples::new(values, dim).unwrap();
    let mut som = Som::initialised(grid, &data, &Init::Pca, 0).unwrap();
    let trainer = TrainConfig::batch(epochs)
        .radius(Schedule::linear(sigma0, 1.0))
        .record(Record {
            quality: true,
            distortion: false,
        })
        .check(&grid)
        .unwrap();
    let report = trainer.train(&mut som, &data, &mut ()).unwrap();
    let points = report
        .history
        .iter()
        .filter_map(|e| e.quality.map(|q| (e.epoch as f64, q.quantization_error)))
        .collect();
    let curve = Curve {
        name: "quantization error".into(),
        points,
    };
    (som, vec![curve])
}

/// The bundled MNIST (10,000 digits) on a 50 × 50 rectangular map.
pub fn mnist() -> Case {
    let root = repo().join("data/mnist-10k");
    let set = idx::load_labelled(
        root.join("images-idx3-ubyte.gz"),
        root.join("labels-idx1-ubyte.gz"),
        &IdxOptions::new().scale_u8(true),
    )
    .unwrap();
    let (som, history) = train(
        Grid::rectangular(50, 50).unwrap(),
        set.values(),
        784,
        2,
        8.0,
    );
    Case {
        name: "mnist",
        som,
        dim: 784,
        labels: set.labels().map(<[String]>::to_vec),
        values: set.into_values(),
        images: Some(ImageShape::grey(28, 28)),
        history,
    }
}

/// The 16 colours of `data/colors/colors16.csv` (named) on a 6 × 8 hexagonal map.
pub fn colours() -> Case {
    let set = csv::load(
        repo().join("data/colors/colors16.csv"),
        &CsvOptions::new().label_name("name"),
    )
    .unwrap();
    let (som, history) = train(Grid::hexagonal(6, 8).unwrap(), set.values(), 3, 20, 3.0);
    Case {
        name: "colours",
        som,
        dim: 3,
        labels: set.labels().map(<[String]>::to_vec),
        values: set.into_values(),
        images: Some(ImageShape::rgb(1, 1)),
        history,
    }
}

/// A CSV of 300 points in four dimensions around three centres (seeded noise), with a
/// `class` column in the middle, loaded through the CSV reader, on a toroidal map.
pub fn labelled_csv(topology: Topology, dir: &std::path::Path) -> Case {
    let path = dir.join(format!("blobs-{topology:?}.csv"));
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    // Roughly normal noise: the sum of four uniforms, centred.
    let mut noise =
        |scale: f32| (0..4).map(|_| rng.random::<f32>()).sum::<f32>() * scale - 2.0 * scale;
    let mut text = String::from("a,b,class,c,d\n");
    let centres = [
        [0.0, 0.0, 0.0, 0.0],
        [3.0, 1.0, -1.0, 0.5],
        [0.5, 3.5, 1.0, -2.0],
    ];
    for i in 0..300 {
        let (class, centre) = (["north", "east", "south"][i % 3], centres[i % 3]);
        let v: Vec<f32> = centre.iter().map(|c| c + noise(0.6)).collect();
        text += &format!("{},{},{class},{},{}\n", v[0], v[1], v[2], v[3]);
    }
    std::fs::write(&path, text).unwrap();
    let set = csv::load(&path, &CsvOptions::new().label_name("class")).unwrap();
    let grid = Grid::new(8, 10, topology, true).unwrap();
    let (som, history) = train(grid, set.values(), 4, 15, 3.0);
    Case {
        name: if topology == Topology::Hexagonal {
            "csv-hex-torus"
        } else {
            "csv-rect-torus"
        },
        som,
        dim: 4,
        labels: set.labels().map(<[String]>::to_vec),
        values: set.into_values(),
        images: None,
        history,
    }
}
