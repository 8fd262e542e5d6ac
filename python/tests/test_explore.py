"""Map clustering, the topology measures and the explorer page from Python."""

import base64
import json
import re

import numpy as np
import pytest

from somkit import Clusters, Grid, Som, SomkitError


@pytest.fixture
def trained(iris_like):
    x, y = iris_like
    som = Som.initialised(Grid(6, 7, "hexagonal"), x, seed=1)
    som.train(x, 10, mode="batch")
    return som, x, y


def test_clusters_of_units_and_samples(trained):
    som, x, _ = trained
    for method in ("ward", "kmeans"):
        c = som.cluster(3, method=method, data=x)
        assert isinstance(c, Clusters)
        assert (c.k, c.method) == (3, method)
        assert c.units.shape == (42,) and c.units.dtype == np.int64
        assert sorted(set(c.units.tolist())) == [0, 1, 2] and c.units[0] == 0
        units, _ = som.bmus(x)
        assert (c.samples == c.units[units]).all()
        assert c.tried == [(3, c.davies_bouldin)]
    auto = som.cluster(k_max=6)
    assert 2 <= auto.k <= 6 and auto.samples is None
    assert [k for k, _ in auto.tried] == [2, 3, 4, 5, 6]
    best = min(d for _, d in auto.tried)
    assert auto.davies_bouldin == best


def test_ward_clusters_are_contiguous_regions(trained):
    som, _, _ = trained
    grid = som.grid
    units = som.cluster(5).units
    for k in range(5):
        members = {u for u in range(grid.units) if units[u] == k}
        seen, todo = set(), [min(members)]
        while todo:
            u = todo.pop()
            if u in seen:
                continue
            seen.add(u)
            todo.extend(n for n in grid.neighbours(u) if n in members)
        assert seen == members


def test_cluster_errors_name_the_problem(trained):
    som, _, _ = trained
    with pytest.raises(SomkitError, match="43"):
        som.cluster(43)
    with pytest.raises(SomkitError, match="method"):
        som.cluster(2, method="dbscan")


def test_topology_measures_in_quality(trained):
    som, x, _ = trained
    plain = som.quality(x)
    assert plain.trustworthiness is None and plain.combined_error is None
    q = som.quality(x, topology=True, neighbours=5)
    assert q.quantization_error == plain.quantization_error
    assert q.neighbours == 5 and q.rank_samples == 150
    assert 0.5 < q.trustworthiness <= 1 and 0.5 < q.neighbourhood_preservation <= 1
    assert q.combined_error >= q.quantization_error
    assert np.isfinite(q.topographic_product)
    sub = som.quality(x, topology=True, neighbours=5, max_samples=60, seed=3)
    assert sub.rank_samples == 60
    assert sub.combined_error == q.combined_error
    assert "trustworthiness" in repr(q)


def test_trustworthiness_matches_a_slow_reference(trained):
    """Venna & Kaski's definition, written out with numpy."""
    som, x, _ = trained
    k = 5
    q = som.quality(x, topology=True, neighbours=k)
    n = len(x)
    units, _ = som.bmus(x)
    pos = som.grid.positions()[units]
    data_d = ((x[:, None, :] - x[None, :, :]) ** 2).sum(-1)
    map_d = ((pos[:, None, :] - pos[None, :, :]) ** 2).sum(-1)
    penalty = 0
    for i in range(n):
        others = [j for j in range(n) if j != i]
        by_data = sorted(others, key=lambda j: (np.float32(data_d[i, j]), j))
        by_map = sorted(others, key=lambda j: (np.float32(map_d[i, j]), j))
        rank = {j: r + 1 for r, j in enumerate(by_data)}
        near_data = set(by_data[:k])
        penalty += sum(rank[j] - k for j in by_map[:k] if j not in near_data)
    expected = 1 - 2 / (n * k * (2 * n - 3 * k - 1)) * penalty
    assert q.trustworthiness == pytest.approx(expected, abs=0.02)


def page_data(html):
    m = re.search(r'<script type="application/json" id="som-data">(.*?)</script>', html, re.S)
    return json.loads(m.group(1))


def test_explore_writes_one_self_contained_page(trained, tmp_path):
    som, x, y = trained
    path = tmp_path / "page.html"
    facts = som.explore(x, labels=y, path=path, title="iris <like>",
                        feature_names=["a", "b", "c", "d"])
    assert facts["path"] == str(path)
    html = path.read_text()
    assert facts["bytes"] == len(html.encode())
    assert (facts["units"], facts["samples"]) == (42, 150)
    assert 2 <= facts["clusters"] <= 10
    assert "<title>iris &lt;like&gt;</title>" in html
    for needle in ("src=", "href=", "https://"):
        assert needle not in html
    data = page_data(html)
    assert data["grid"]["hexagonal"] is True
    assert data["features"] == ["a", "b", "c", "d"]
    assert data["labels"]["classes"] == ["0", "1", "2"]
    bmu = np.frombuffer(base64.b64decode(data["bmu"]["data"]), dtype="<u4")
    units, _ = som.bmus(x)
    assert (bmu == units).all()
    assert list(tmp_path.iterdir()) == [path]


def test_explore_images_and_errors(tmp_path):
    rng = np.random.default_rng(0)
    x = rng.random((60, 12), dtype=np.float32)
    som = Som.initialised(Grid(3, 3), x, seed=0)
    som.train(x, 3, mode="batch")
    facts = som.explore(x, path=tmp_path / "img.html", image_shape=(3, 4))
    data = page_data((tmp_path / "img.html").read_text())
    assert (data["images"]["width"], data["images"]["height"]) == (4, 3)
    assert facts["samples"] == 60
    with pytest.raises(SomkitError, match="image shape"):
        som.explore(x, path=tmp_path / "bad.html", image_shape=(5, 5))
    with pytest.raises(SomkitError, match="labels"):
        som.explore(x, labels=[1, 2], path=tmp_path / "bad.html")
    assert not (tmp_path / "bad.html").exists()
