//! The page in a real browser: Debian's Chromium, headless, driven over the DevTools
//! protocol (see `cdp.rs`). For the bundled MNIST on a 50 × 50 map, the colours on a
//! hexagonal map and a labelled CSV on two toroidal maps, the test opens the page from
//! disk and checks that
//!
//! * no console error, exception or failed load happens, and no request leaves the page
//!   (the only request is the page's own file);
//! * one cell is drawn per unit, and cells have the colours of the U-matrix computed here;
//! * hovering a cell shows its unit and hit count; clicking it lists exactly its samples;
//! * dragging over cells selects those cells and their samples, which the scatter draws in
//!   the highlight colour; dragging over the scatter selects the samples inside the box
//!   (recomputed here from the PCA plane) and their cells;
//! * the clusters are the Ward cuts computed here, at the opening k and after moving the
//!   slider;
//!
//! and writes each page and a screenshot to `target/tmp/explore-browser/`. It also
//! measures the hover time (from the mouse event to the end of its handler, with
//! `performance.now()`) and prints it with the page size and the time to make it; it
//! asserts no time.
//!
//! It needs `chromium`, so it is ignored by a plain `cargo test`; `.ci/run` installs
//! Chromium and runs it with `cargo test -p somkit-explore --test tests browser -- --ignored`.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::time::Instant;

use serde_json::{json, Value};
use somkit::projection::Projection;
use somkit::{ClusterCount, Topology, WardTree};
use somkit_explore::palette;

use crate::cdp::{self, Browser};
use crate::common::{self, Case};

const WIDTH: u32 = 1700;
const HEIGHT: u32 = 1400;
/// The highlight colour of selected samples in the scatter.
const HIGHLIGHT: [u64; 4] = [0xd6, 0x27, 0x28, 255];

fn output_dir() -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("explore-browser");
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
#[ignore = "needs Debian's chromium; .ci/run installs it and runs this test"]
fn browser_pages_work_and_answer_the_mouse() {
    let Some(binary) = cdp::chromium() else {
        panic!("chromium is not installed: apt-get install chromium");
    };
    let out = output_dir();
    let scratch = tempfile::tempdir().unwrap();
    let mut browser = Browser::launch(binary, &scratch.path().join("profile"), WIDTH, HEIGHT);
    let cases = [
        common::mnist(),
        common::colours(),
        common::labelled_csv(Topology::Hexagonal, scratch.path()),
        common::labelled_csv(Topology::Rectangular, scratch.path()),
    ];
    for case in &cases {
        check_case(&mut browser, case, &out);
    }
}

fn check_case(browser: &mut Browser, case: &Case, out: &Path) {
    let samples = case.samples();
    let started = Instant::now();
    let page = case.explorer(&samples).render().unwrap();
    let render_seconds = started.elapsed().as_secs_f64();
    let path = out.join(format!("{}.html", case.name));
    std::fs::write(&path, page.html()).unwrap();
    let url = format!("file://{}", path.canonicalize().unwrap().display());
    browser.open(&url);
    wait_until_ready(browser);
    let facts = Facts::of(case);

    check_cells(browser, case, &facts);
    check_hover_and_click(browser, case, &facts);
    check_map_brush(browser, case, &facts);
    check_scatter_brush(browser, case, &facts);
    check_clusters(browser, case);
    let hover = hover_times(browser, case);
    let shot = out.join(format!("{}.png", case.name));
    std::fs::write(&shot, browser.screenshot()).unwrap();
    check_quiet(browser, &url, case.name);
    println!(
        "{}: {} units, {} samples, page {} bytes ({:.1} MB), made in {:.2} s (test build), \
         hover handler max {:.2} ms, event to handled max {:.2} ms (median {:.2}), screenshot {}",
        case.name,
        case.som.units(),
        samples.len(),
        page.facts().bytes,
        page.facts().bytes as f64 / 1e6,
        render_seconds,
        hover.handler_max,
        hover.event_max,
        hover.event_median,
        shot.display()
    );
}

/// What the test computes itself: hits, samples per unit, the U-matrix colours.
struct Facts {
    units: Vec<usize>,
    hits: Vec<u64>,
}

impl Facts {
    fn of(case: &Case) -> Facts {
        let samples = case.samples();
        let units: Vec<usize> = case
            .som
            .bmus(&samples)
            .unwrap()
            .iter()
            .map(|b| b.unit)
            .collect();
        let mut hits = vec![0u64; case.som.units()];
        for &u in &units {
            hits[u] += 1;
        }
        Facts { units, hits }
    }

    fn samples_of(&self, units: &BTreeSet<usize>) -> Vec<usize> {
        (0..self.units.len())
            .filter(|i| units.contains(&self.units[*i]))
            .collect()
    }
}

fn wait_until_ready(browser: &mut Browser) {
    let deadline = Instant::now() + std::time::Duration::from_secs(30);
    while browser.eval("!!(window.somExplore && window.somExplore.ready)") != json!(true) {
        assert!(
            Instant::now() < deadline,
            "the page never became ready: {:?}",
            browser.events
        );
        std::thread::sleep(std::time::Duration::from_millis(50));
    }
}

/// No exception, console error or failed load; no request but the page itself.
fn check_quiet(browser: &mut Browser, url: &str, name: &str) {
    browser.eval("1"); // collect the events sent so far
    for event in &browser.events {
        let method = event["method"].as_str().unwrap_or("");
        let params = &event["params"];
        match method {
            "Runtime.exceptionThrown" => panic!("{name}: exception {params}"),
            "Runtime.consoleAPICalled" => {
                let kind = params["type"].as_str().unwrap_or("");
                assert!(
                    !matches!(kind, "error" | "assert" | "warning"),
                    "{name}: console {kind}: {params}"
                );
            }
            "Log.entryAdded" => {
                assert_ne!(
                    params["entry"]["level"], "error",
                    "{name}: log error {params}"
                );
            }
            "Network.requestWillBeSent" => {
                assert_eq!(
                    params["request"]["url"], url,
                    "{name}: the page made a request"
                );
            }
            "Network.loadingFailed" => panic!("{name}: a load failed: {params}"),
            _ => {}
        }
    }
}

fn check_cells(browser: &mut Browser, case: &Case, _facts: &Facts) {
    let units = case.som.units();
    assert_eq!(
        browser.eval("document.querySelectorAll('#map .cell').length"),
        json!(units),
        "{}",
        case.name
    );
    let umatrix: Vec<f64> = case
        .som
        .u_matrix()
        .iter()
        .map(|u| *u as f32 as f64)
        .collect();
    let (lo, hi) = umatrix
        .iter()
        .fold((f64::MAX, f64::MIN), |(l, h), &v| (l.min(v), h.max(v)));
    let argmax = (0..units)
        .max_by(|&a, &b| umatrix[a].total_cmp(&umatrix[b]))
        .unwrap();
    let argmin = (0..units)
        .min_by(|&a, &b| umatrix[a].total_cmp(&umatrix[b]))
        .unwrap();
    for u in [0, units / 2, units - 1, argmax, argmin, units / 3] {
        let expected =
            palette::hex(palette::SEQUENTIAL[palette::sequential_index(umatrix[u], lo, hi)]);
        let fill = browser.eval(&format!(
            "document.querySelector('#map .cell[data-u=\"{u}\"]').getAttribute('fill')"
        ));
        assert_eq!(
            fill,
            json!(expected),
            "{}: colour of unit {u} (U-matrix {})",
            case.name,
            umatrix[u]
        );
    }
}

/// The centre of unit `u`'s cell in viewport coordinates.
fn cell_centre(browser: &mut Browser, u: usize) -> (f64, f64) {
    let r = browser.eval(&format!(
        "(() => {{ const r = document.querySelector('#map .cell[data-u=\"{u}\"]').getBoundingClientRect(); \
         return [r.left + r.width / 2, r.top + r.height / 2]; }})()"
    ));
    (r[0].as_f64().unwrap(), r[1].as_f64().unwrap())
}

fn check_hover_and_click(browser: &mut Browser, case: &Case, facts: &Facts) {
    let busiest = (0..facts.hits.len())
        .max_by_key(|&u| (facts.hits[u], std::cmp::Reverse(u)))
        .unwrap();
    let mut probes = vec![busiest];
    probes.extend((0..facts.hits.len()).find(|&u| facts.hits[u] == 0));
    for u in probes {
        let (x, y) = cell_centre(browser, u);
        browser.mouse("mouseMoved", x, y);
        let unit = browser.eval("document.getElementById('hover-unit').textContent");
        assert!(
            unit.as_str().unwrap().starts_with(&format!("{u} (")),
            "{}: hovered {unit}",
            case.name
        );
        let hits = browser.eval("document.getElementById('hover-hits').textContent");
        assert_eq!(
            hits,
            json!(facts.hits[u].to_string()),
            "{}: hits of unit {u}",
            case.name
        );
    }
    let (x, y) = cell_centre(browser, busiest);
    browser.mouse("mousePressed", x, y);
    browser.mouse("mouseReleased", x, y);
    let listed = browser.eval(
        "[...document.querySelectorAll('#sample-list tr[data-row]')].map(r => [Number(r.dataset.row), r.cells[2].textContent])",
    );
    let listed: Vec<(usize, String)> = listed
        .as_array()
        .unwrap()
        .iter()
        .map(|r| {
            (
                r[0].as_u64().unwrap() as usize,
                r[1].as_str().unwrap().to_owned(),
            )
        })
        .collect();
    let mut rows: Vec<usize> = listed.iter().map(|r| r.0).collect();
    rows.sort_unstable();
    let expected = facts.samples_of(&BTreeSet::from([busiest]));
    assert_eq!(
        rows,
        expected[..expected.len().min(500)],
        "{}: samples of unit {busiest}",
        case.name
    );
    if let Some(labels) = &case.labels {
        for (row, label) in &listed {
            assert_eq!(&labels[*row], label, "{}: label of row {row}", case.name);
        }
    }
}

/// The SVG's user-to-viewport transform [a, b, c, d, e, f].
fn map_transform(browser: &mut Browser) -> [f64; 6] {
    let m = browser.eval("(() => { const m = document.getElementById('map').getScreenCTM(); return [m.a, m.b, m.c, m.d, m.e, m.f]; })()");
    std::array::from_fn(|i| m[i].as_f64().unwrap())
}

fn selection(browser: &mut Browser) -> (Vec<usize>, Vec<usize>) {
    let s = browser.eval("window.somExplore.selection()");
    let list = |v: &Value| {
        v.as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_u64().unwrap() as usize)
            .collect()
    };
    (list(&s["units"]), list(&s["samples"]))
}

/// The scatter's transform and the canvas's place on the page.
struct Scatter {
    xmin: f64,
    ymin: f64,
    sx: f64,
    sy: f64,
    pad: f64,
    height: f64,
    left: f64,
    top: f64,
    scale: f64,
    size: f64,
}

impl Scatter {
    fn read(browser: &mut Browser) -> Scatter {
        let t = browser.eval(
            "(() => { const t = window.somExplore.scatterTransform; const c = document.getElementById('scatter'); \
             const r = c.getBoundingClientRect(); return [t.xmin, t.ymin, t.sx, t.sy, t.pad, t.height, r.left, r.top, r.width / c.width, c.width]; })()",
        );
        let v: Vec<f64> = t
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        Scatter {
            xmin: v[0],
            ymin: v[1],
            sx: v[2],
            sy: v[3],
            pad: v[4],
            height: v[5],
            left: v[6],
            top: v[7],
            scale: v[8],
            size: v[9],
        }
    }

    /// Canvas coordinates of every sample, as the page stores them (f32).
    fn points(&self, case: &Case) -> Vec<(f32, f32)> {
        let samples = case.samples();
        let xy = Projection::pca(&samples, 2.min(case.dim))
            .unwrap()
            .project_all(&samples);
        let axes = 2.min(case.dim);
        (0..samples.len())
            .map(|i| {
                let (x, y) = (
                    xy[i * axes] as f64,
                    if axes == 2 {
                        xy[i * axes + 1] as f64
                    } else {
                        0.0
                    },
                );
                let px = self.pad + (x - self.xmin) * self.sx;
                let py = self.height - self.pad - (y - self.ymin) * self.sy;
                (px as f32, py as f32)
            })
            .collect()
    }
}

fn check_map_brush(browser: &mut Browser, case: &Case, facts: &Facts) {
    let grid = *case.som.grid();
    let (r0, c0, r1, c1) = (
        grid.rows() / 4,
        grid.cols() / 4,
        grid.rows() * 3 / 4,
        grid.cols() / 2,
    );
    let (a, b) = (
        grid.position(grid.index(r0, c0)),
        grid.position(grid.index(r1, c1)),
    );
    // A box from 0.3 beyond one centre to 0.3 beyond the other: no centre lies on its edge.
    let (x0, y0, x1, y1) = (a.0 - 0.3, a.1 - 0.3, b.0 + 0.3, b.1 + 0.3);
    let m = map_transform(browser);
    let to_view = |x: f64, y: f64| (m[0] * x + m[2] * y + m[4], m[1] * x + m[3] * y + m[5]);
    browser.drag(to_view(x0, y0), to_view(x1, y1));
    let expected: BTreeSet<usize> = (0..grid.len())
        .filter(|&u| {
            let (x, y) = grid.position(u);
            x >= x0 && x <= x1 && y >= y0 && y <= y1
        })
        .collect();
    let (units, samples) = selection(browser);
    assert_eq!(
        units,
        expected.iter().copied().collect::<Vec<_>>(),
        "{}: brushed cells",
        case.name
    );
    let expected_samples = facts.samples_of(&expected);
    same_list(
        &samples,
        &expected_samples,
        &format!("{}: samples of the brushed cells", case.name),
    );
    // The scatter draws those samples in the highlight colour.
    let scatter = Scatter::read(browser);
    let points = scatter.points(case);
    for &i in expected_samples.iter().take(5) {
        let (px, py) = points[i];
        let pixel = browser.eval(&format!(
            "Array.from(document.getElementById('scatter').getContext('2d').getImageData({}, {}, 1, 1).data)",
            px.floor(),
            py.floor()
        ));
        let pixel: Vec<u64> = pixel
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_u64().unwrap())
            .collect();
        // Canvas colour conversion may move a channel by a unit or two.
        let near = pixel.iter().zip(HIGHLIGHT).all(|(p, h)| p.abs_diff(h) <= 3);
        assert!(
            near,
            "{}: sample {i} at ({px}, {py}) is {pixel:?}, not highlighted",
            case.name
        );
    }
}

fn check_scatter_brush(browser: &mut Browser, case: &Case, facts: &Facts) {
    let scatter = Scatter::read(browser);
    // Integer viewport coordinates around the canvas's middle.
    let view = |f: f64, left: f64| (left + f * scatter.size * scatter.scale).round();
    let (vx0, vy0) = (view(0.35, scatter.left), view(0.3, scatter.top));
    let (vx1, vy1) = (view(0.65, scatter.left), view(0.7, scatter.top));
    browser.drag((vx0, vy0), (vx1, vy1));
    // The box in canvas pixels, as the page read it from the mouse: within a pixel of
    // where the mouse went.
    let brush = browser.eval("window.somExplore.lastBrush");
    let brush: Vec<f64> = brush
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    let canvas = |v: f64, origin: f64| (v - origin) / scatter.scale;
    let dragged = [
        canvas(vx0, scatter.left),
        canvas(vy0, scatter.top),
        canvas(vx1, scatter.left) - canvas(vx0, scatter.left),
        canvas(vy1, scatter.top) - canvas(vy0, scatter.top),
    ];
    for (b, d) in brush.iter().zip(dragged) {
        assert!(
            (b - d).abs() <= 1.0,
            "{}: brushed {brush:?}, dragged {dragged:?}",
            case.name
        );
    }
    let (x0, y0, x1, y1) = (brush[0], brush[1], brush[0] + brush[2], brush[1] + brush[3]);
    let expected: Vec<usize> = scatter
        .points(case)
        .iter()
        .enumerate()
        .filter(|(_, (px, py))| {
            let (px, py) = (*px as f64, *py as f64);
            px >= x0 && px <= x1 && py >= y0 && py <= y1
        })
        .map(|(i, _)| i)
        .collect();
    let (units, samples) = selection(browser);
    assert!(!expected.is_empty(), "{}: the box holds samples", case.name);
    same_list(
        &samples,
        &expected,
        &format!("{}: brushed samples", case.name),
    );
    let cells: BTreeSet<usize> = expected.iter().map(|&i| facts.units[i]).collect();
    assert_eq!(
        units,
        cells.into_iter().collect::<Vec<_>>(),
        "{}: cells of the brushed samples",
        case.name
    );
    let outline = browser.eval("document.getElementById('selection').getAttribute('d').length > 0");
    assert_eq!(
        outline,
        json!(true),
        "{}: the map outlines the cells",
        case.name
    );
}

fn check_clusters(browser: &mut Browser, case: &Case) {
    let som = &case.som;
    let tree = WardTree::new(som);
    let opened = tree
        .choose(
            som,
            ClusterCount::DaviesBouldin {
                min: 2,
                max: 10.min(som.units()),
            },
        )
        .unwrap();
    let page: Vec<u32> =
        serde_json::from_value(browser.eval("window.somExplore.clusters()")).unwrap();
    assert_eq!(
        page,
        opened.clusters.of_units(),
        "{}: clusters at the opening k",
        case.name
    );
    let k = 3;
    browser.eval(&format!(
        "(() => {{ const s = document.getElementById('k'); s.value = {k}; s.dispatchEvent(new Event('input')); }})()"
    ));
    let page: Vec<u32> =
        serde_json::from_value(browser.eval("window.somExplore.clusters()")).unwrap();
    assert_eq!(
        page,
        tree.cut(k).unwrap().of_units(),
        "{}: clusters at k = {k}",
        case.name
    );
    let borders = browser.eval("document.getElementById('borders').getAttribute('d').length > 0");
    assert_eq!(
        borders,
        json!(true),
        "{}: cluster borders are drawn",
        case.name
    );
}

/// Equal lists, or a message naming the first few differences (the lists can be long).
fn same_list(found: &[usize], expected: &[usize], what: &str) {
    if found != expected {
        let f: BTreeSet<_> = found.iter().collect();
        let e: BTreeSet<_> = expected.iter().collect();
        let missing: Vec<_> = e.difference(&f).take(10).collect();
        let extra: Vec<_> = f.difference(&e).take(10).collect();
        panic!(
            "{what}: {} found, {} expected; missing {missing:?}, extra {extra:?}",
            found.len(),
            expected.len()
        );
    }
}

struct HoverTimes {
    handler_max: f64,
    event_max: f64,
    event_median: f64,
}

/// Hovers 40 cells spread over the map and reads the page's own timing of each.
fn hover_times(browser: &mut Browser, case: &Case) -> HoverTimes {
    let units = case.som.units();
    let (mut handler, mut event) = (Vec::new(), Vec::new());
    for step in 0..40 {
        let u = (step * 7919 + 13) % units;
        let (x, y) = cell_centre(browser, u);
        browser.mouse("mouseMoved", x, y);
        let last = browser.eval("window.somExplore.lastHover");
        assert_eq!(last["unit"], json!(u), "{}: hovered unit", case.name);
        handler.push(last["handlerMs"].as_f64().unwrap());
        event.push(last["sinceEventMs"].as_f64().unwrap());
    }
    event.sort_by(f64::total_cmp);
    HoverTimes {
        handler_max: handler.iter().copied().fold(0.0, f64::max),
        event_max: *event.last().unwrap(),
        event_median: event[event.len() / 2],
    }
}
