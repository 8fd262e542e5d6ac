//! Criterion benchmarks: the exact solver on the instances shared with
//! `bench/assign_lap.py` (against the `lapjv` crate), the enumeration of the 12! = 479,001,600
//! permutations of a 12 × 12 instance with histogram, and the K-neuron SOM on K = M = 1000.
//!
//! `cargo bench -p somkit-assign --bench assign`
use std::path::PathBuf;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use somkit_assign::enumerate::{enumerate, EnumerationOptions};
use somkit_assign::exact::{self, lap, CostMatrix};
use somkit_assign::generate::Generator;
use somkit_assign::som::{KNeuronParams, KNeuronSom};
use somkit_assign::Instance;

/// The instance file `bench/out/assign_lap_nN.json`, written (as `lap_time write` does)
/// when missing, so that scipy and this bench solve the same instance.
fn lap_instance(n: usize) -> Instance {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../bench/out");
    let path = dir.join(format!("assign_lap_n{n}.json"));
    if let Ok(text) = std::fs::read_to_string(&path) {
        if let Ok(inst) = Instance::from_json(&text) {
            return inst;
        }
    }
    let inst = Generator::new(n, n).generate(n as u64).unwrap();
    let _ = std::fs::create_dir_all(&dir);
    let _ = std::fs::write(&path, inst.to_json());
    inst
}

fn exact_solver(c: &mut Criterion) {
    let mut g = c.benchmark_group("exact");
    g.sample_size(10);
    g.measurement_time(Duration::from_secs(20));
    for n in [1000usize, 4000] {
        let inst = lap_instance(n);
        let m = CostMatrix::new(n, n, inst.distance_matrix()).unwrap();
        g.bench_with_input(BenchmarkId::new("somkit_lap", n), &m, |b, m| {
            b.iter(|| lap::solve(m).cost)
        });
        if n <= 1000 {
            let arr = ndarray::Array2::from_shape_vec((n, n), m.as_slice().to_vec()).unwrap();
            g.bench_with_input(BenchmarkId::new("lapjv_crate", n), &arr, |b, a| {
                b.iter(|| lapjv::lapjv(a).unwrap().0.len())
            });
        }
    }
    let inst = Generator::new(1000, 700).generate(1).unwrap();
    g.bench_function("reduction_k1000_m700", |b| {
        b.iter(|| exact::solve(&inst).unwrap().cost)
    });
    g.finish();
}

fn enumeration(c: &mut Criterion) {
    let mut g = c.benchmark_group("enumerate");
    g.sample_size(10);
    g.measurement_time(Duration::from_secs(30));
    let inst = Generator::new(12, 12).generate(1).unwrap();
    let opt = exact::solve(&inst).unwrap().assignment;
    let opts = EnumerationOptions::default().bins(100).query(opt);
    g.throughput(Throughput::Elements(479_001_600));
    g.bench_function("k12_m12_hist100", |b| {
        b.iter(|| enumerate(&inst, &opts).unwrap().count)
    });
    g.finish();
}

fn som(c: &mut Criterion) {
    let mut g = c.benchmark_group("som");
    g.sample_size(10);
    g.measurement_time(Duration::from_secs(30));
    let inst = Generator::new(1000, 1000).generate(1).unwrap();
    let s = KNeuronSom::new(KNeuronParams::default()).unwrap();
    g.bench_function("kneuron_k1000_m1000", |b| {
        b.iter(|| s.solve(&inst).unwrap().cost)
    });
    g.finish();
}

criterion_group!(benches, exact_solver, enumeration, som);
criterion_main!(benches);
