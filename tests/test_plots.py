"""Plots: content types, non-trivial images that follow the input, the pump's point where it
belongs, and the plotted data against direct solver calls (app/plots.py, app/routes/plots.py)."""

from __future__ import annotations

import io

import numpy as np
import pytest
from PIL import Image

from app import plots
from app.routes.plots import choose_format
from solver.model import Model
from solver.orbits import eq20_bound, pm10_orbits, pm10_rhs
from solver.plc import epsilon_crit

MODEL = {"delta": 1.0e-4, "kappa": 1.0e3, "beta": 1.0e-4, "epsilon": 2.0e-5, "eta": 0.2,
         "zeta": 0.0}
PUMP_RGB = np.array([0xD5, 0x5E, 0x00])


def _png(content: bytes) -> np.ndarray:
    img = Image.open(io.BytesIO(content))
    assert img.format == "PNG"
    return np.asarray(img.convert("RGB")).astype(int)


def _colours(rgb: np.ndarray) -> int:
    return len(np.unique(rgb.reshape(-1, 3), axis=0))


def _points(header: str) -> list[tuple[float, float]]:
    return [tuple(map(float, p.split(","))) for p in header.split(";") if p]


def _near_pump_colour(rgb: np.ndarray, fx: float, fy: float, r: int = 3) -> bool:
    h, w, _ = rgb.shape
    x, y = int(round(fx * w)), int(round(fy * h))
    patch = rgb[max(0, y - r):y + r + 1, max(0, x - r):x + r + 1].reshape(-1, 3)
    return bool(np.any(np.abs(patch - PUMP_RGB).max(axis=1) <= 12))


@pytest.fixture(scope="module")
def existence(client_module):
    return client_module.post("/v1/plots/existence", json={"model": MODEL, "grid": 40})


@pytest.fixture(scope="module")
def client_module():
    from tests.conftest import make_client

    with make_client() as c:
        yield c


def test_existence_png_is_800px_wide_many_colours_and_marks_the_pump(existence):
    assert existence.status_code == 200
    assert existence.headers["content-type"] == "image/png"
    rgb = _png(existence.content)
    assert rgb.shape[1] == 800 and rgb.shape[0] >= 400
    assert _colours(rgb) > 50
    pts = _points(existence.headers["x-pump-point"])
    assert len(pts) == 2  # one star per panel (m = 1, 2)
    for fx, fy in pts:
        assert 0 < fx < 1 and 0 < fy < 1
        assert _near_pump_colour(rgb, fx, fy), (fx, fy)
    assert pts[0][0] < 0.5 < pts[1][0]


def test_existence_point_moves_with_epsilon_and_image_changes_with_beta(client_module, existence):
    up = client_module.post("/v1/plots/existence", json={
        "model": {**MODEL, "epsilon": 2.0e-4}, "grid": 40, "periods": [1, 2],
        "epsilon_range": [1e-13, 1e-3]})
    base = client_module.post("/v1/plots/existence", json={
        "model": MODEL, "grid": 40, "epsilon_range": [1e-13, 1e-3]})
    (x_up, y_up), (x_b, y_b) = _points(up.headers["x-pump-point"])[0], \
        _points(base.headers["x-pump-point"])[0]
    assert x_up == pytest.approx(x_b, abs=1e-4)
    # one decade of epsilon on a 10-decade log axis: the star moves up by a tenth of the axes
    assert y_up < y_b
    other = client_module.post("/v1/plots/existence", json={
        "model": {**MODEL, "beta": 3.0e-4}, "grid": 40})
    a, b = _png(existence.content), _png(other.content)
    assert a.shape == b.shape and np.mean(np.any(a != b, axis=2)) > 0.01


def test_existence_point_fraction_matches_log_axes():
    m = Model(**MODEL)
    data = plots.existence_data(m, (1,), (1e-6, 1e-2), (1e-12, 1e-2), grid=20)
    r = plots.existence_figure(data)
    (fx, fy), = plots.point_fractions(r)
    ax = r.figure.axes[0]
    box = ax.get_window_extent()
    w, h = r.figure.canvas.get_width_height()
    # the pump at delta = 1e-4 (half way on 1e-6..1e-2), epsilon = 2e-5 on 1e-12..1e-2
    assert fx * w == pytest.approx(box.x0 + 0.5 * box.width, abs=0.5)
    frac_y = (np.log10(2e-5) + 12) / 10
    assert (1 - fy) * h == pytest.approx(box.y0 + frac_y * box.height, abs=0.5)


def test_existence_data_are_the_exact_solver_values():
    m = Model(**MODEL)
    data = plots.existence_data(m, (1, 3), grid=24)
    line = Model(data.delta, m.kappa, m.beta, 0.0, m.eta, m.zeta)
    np.testing.assert_allclose(data.eps_crit, epsilon_crit(line), rtol=1e-14)
    for mm in (1, 3):
        np.testing.assert_allclose(data.exist_bound[mm], np.abs(pm10_rhs(line, mm)), rtol=1e-14)
        # (20) corrected is its leading order: agreement to O(delta^2) relative
        np.testing.assert_allclose(data.exist_bound[mm], eq20_bound(line, mm), rtol=1e-3)
    dd, ee = np.meshgrid(data.delta, data.epsilon)
    ref = pm10_orbits(Model(dd, m.kappa, m.beta, ee, m.eta, m.zeta), m_max=3, stability=False)
    np.testing.assert_array_equal(data.adm_in[3], ref.admissible[:, :, 2, 0])
    np.testing.assert_array_equal(data.adm_out[1], ref.admissible[:, :, 0, 1])
    # an admissible orbit exists, i.e. lies above the existence bound ((18))
    for mm in (1, 3):
        assert np.all(~data.adm_in[mm] | (ee >= 0.999 * data.exist_bound[mm][None, :]))
    # (22) for odd m: eps < beta - pi m^2 delta / (4 (1 - eta^2))
    c = np.pi * data.delta / (4 * (1 - m.eta**2))
    np.testing.assert_allclose(np.nan_to_num(data.eq22[1]), np.clip(m.beta - c, 0, None),
                               rtol=1e-12, atol=0)


def test_svg_by_format_or_accept_header(client_module):
    r = client_module.post("/v1/plots/existence?format=svg", json={"model": MODEL, "grid": 20})
    assert r.status_code == 200 and r.headers["content-type"] == "image/svg+xml"
    assert r.content.lstrip().startswith(b"<?xml") and b"<svg" in r.content[:2000]
    r2 = client_module.post("/v1/plots/existence", json={"model": MODEL, "grid": 20},
                            headers={"Accept": "image/svg+xml"})
    assert r2.headers["content-type"] == "image/svg+xml"
    assert choose_format(None, "image/png, image/svg+xml") == "png"
    assert choose_format(None, "image/svg+xml;q=0.9, */*") == "svg"
    assert choose_format("png", "image/svg+xml") == "png"
    assert choose_format(None, None) == "png"


def test_time_series_plots_phi_inside_the_band_with_beta_lines(client_module):
    m = Model(**MODEL)
    data = plots.series_data(m, "orbit", m=1, periods=3, points=600)
    assert len(data.runs) == 2  # both P(1,1,0) phases exist for this pump
    for run in data.runs:
        assert np.all(np.abs(run.phi) <= m.beta * (1 + 1e-9))  # impacting model: |Phi| <= beta
        assert run.phi.max() == pytest.approx(m.beta, rel=1e-6)  # it impacts +beta
    fig = plots.series_figure(data).figure
    ys = {round(float(np.asarray(line.get_ydata())[0]) / m.beta, 9)
          for line in fig.axes[0].lines if len(line.get_ydata()) == 2}
    assert {1.0, -1.0} <= ys
    r = client_module.post("/v1/plots/time-series", json={"model": MODEL, "periods": 3,
                                                          "points": 600})
    assert r.status_code == 200 and r.headers["content-type"] == "image/png"
    rgb = _png(r.content)
    assert rgb.shape[1] == 800 and _colours(rgb) > 20
    plc = client_module.post("/v1/plots/time-series", json={"model": MODEL, "initial": "plc",
                                                            "stiffness": "finite", "periods": 2})
    assert plc.status_code == 200 and plc.content != r.content


def test_time_series_without_the_orbit_says_so_and_starts_silent():
    # P(1,1,0) needs epsilon above ~delta^2/6 (18): with epsilon = 0 no orbit exists
    data = plots.series_data(Model(**{**MODEL, "epsilon": 0.0}), "orbit", m=1, periods=2,
                             points=200)
    (run,) = data.runs
    assert run.label.startswith("no P(1,1,0) orbit exists")
    assert run.attractor == "PLC"


def test_basin_map_counts_every_start(client_module):
    m = Model(**MODEL)
    data = plots.basin_data(m, 5, 4, periods=4, transient_periods=10)
    assert data.types.shape == (4, 5)
    assert sum(data.counts.values()) == 20
    assert np.all(np.abs(data.phi) <= m.beta)
    r = client_module.post("/v1/plots/basins", json={"model": MODEL, "n_phi": 5, "n_psi": 4,
                                                     "periods": 4, "transient_periods": 10})
    assert r.status_code == 200 and r.headers["content-type"] == "image/png"
    assert _colours(_png(r.content)) > 10


def test_finite_stiffness_basin_map_is_the_solvers(client_module):
    """stiffness = finite: the map's classes are those of basins(..., stiffness="finite"), and
    the image differs from the impacting model's (its title names the model)."""
    from solver.simulate import basins

    m = Model(**MODEL)
    data = plots.basin_data(m, 4, 3, periods=4, transient_periods=10, stiffness="finite")
    direct = basins(m, n_phi=4, n_psi=3, periods=4, transient_periods=10, stiffness="finite")
    assert data.stiffness == "finite" and data.types.tolist() == direct.types.astype(str).tolist()
    body = {"model": MODEL, "n_phi": 4, "n_psi": 3, "periods": 4, "transient_periods": 10}
    fin = client_module.post("/v1/plots/basins", json={**body, "stiffness": "finite"})
    imp = client_module.post("/v1/plots/basins", json=body)
    assert fin.status_code == 200 and fin.headers["content-type"] == "image/png"
    assert fin.content != imp.content
    bad = client_module.post("/v1/plots/basins", json={**body, "stiffness": "soft"})
    assert bad.status_code == 422 and bad.json()["detail"][0]["field"] == "stiffness"


def _sweep_points(flip=False):
    xs, ys = [1e-4, 2e-4, 3e-4, 4e-4], [1e-5, 2e-5, 3e-5]
    return [{"x": x, "y": y, "z": (x if not flip else 5e-4 - x) / y / 3.0}
            for y in ys for x in xs]


SWEEP = {"x_axis": {"name": "delta", "unit": "-"}, "y_axis": {"name": "epsilon", "unit": "rad"},
         "z_axis": {"name": "margin", "unit": "-"}, "points": _sweep_points(),
         "contours": [2.0], "point": [2e-4, 2e-5], "title": "margin"}


def test_sweep_heat_map_marks_the_point_and_follows_the_values(client_module):
    r = client_module.post("/v1/plots/sweep", json=SWEEP)
    assert r.status_code == 200 and r.headers["content-type"] == "image/png"
    rgb = _png(r.content)
    assert _colours(rgb) > 50
    (fx, fy), = _points(r.headers["x-pump-point"])
    assert _near_pump_colour(rgb, fx, fy)
    r2 = client_module.post("/v1/plots/sweep", json={**SWEEP, "points": _sweep_points(True)})
    assert np.mean(np.any(_png(r2.content) != rgb, axis=2)) > 0.05


def test_sweep_grid_is_recognised_and_scattered_points_are_kept():
    pts = np.array([(p["x"], p["y"], p["z"]) for p in _sweep_points()])
    data = plots.sweep_data(pts[::-1], "x", "y", "z")   # order does not matter
    assert data.grid and data.z.shape == (3, 4)
    np.testing.assert_allclose(data.z[1, 2], 3e-4 / 2e-5 / 3.0)
    scattered = plots.sweep_data(pts[:-1], "x", "y", "z")   # one cell missing: not a full grid
    assert not scattered.grid and scattered.z.shape == (11,)
    logged = plots.sweep_data(np.vstack([pts, [[-1.0, 1e-5, 2.0]]]), "x", "y", "z", log_x=True)
    assert logged.grid  # the point off the log axis is left out
    r = plots.sweep_figure(scattered)
    assert r.figure.axes[0].collections  # drawn as markers


def test_plot_requests_are_strict(client_module):
    r = client_module.post("/v1/plots/existence", json={"model": MODEL, "colour": "red"})
    assert r.status_code == 422 and r.json()["detail"][0]["field"] == "colour"
    r = client_module.post("/v1/plots/existence", json={"model": MODEL, "design": {}})
    assert r.status_code == 422
    r = client_module.post("/v1/plots/sweep", json={**SWEEP, "points": []})
    assert r.status_code == 422 and r.json()["detail"][0]["field"] == "points"
    r = client_module.post("/v1/plots/basins", json={"model": MODEL, "n_phi": 100})
    assert r.status_code == 422 and r.json()["detail"][0]["field"] == "n_phi"


def test_a_client_asking_only_for_bytes_gets_the_image_as_octet_stream(client_module):
    body = {"model": {"delta": 1e-4, "kappa": 1e3, "beta": 1e-4, "epsilon": 2e-5}, "grid": 20}
    r = client_module.post("/v1/plots/existence", json=body,
                           headers={"accept": "application/octet-stream"})
    assert r.status_code == 200 and r.headers["content-type"] == "application/octet-stream"
    assert r.content[:8] == b"\x89PNG\r\n\x1a\n"
    r = client_module.post("/v1/plots/existence", json=body,
                           headers={"accept": "image/png, application/octet-stream"})
    assert r.headers["content-type"] == "image/png"


def test_plot_routes_are_documented_as_images(client_module):
    spec = client_module.get("/openapi.json").json()
    for path in ("existence", "time-series", "basins", "sweep"):
        op = spec["paths"][f"/v1/plots/{path}"]["post"]
        content = op["responses"]["200"]["content"]
        # image types first; octet-stream last, for generators that know no image type
        assert list(content) == ["image/png", "image/svg+xml", "application/octet-stream"]
        assert "X-Pump-Point" in op["responses"]["200"]["headers"]
        assert {"422", "413"} <= set(op["responses"])
        assert any(p["name"] == "format" for p in op["parameters"])


def test_simulating_plots_past_the_request_budget_are_a_422_naming_the_size(client_module,
                                                                           monkeypatch):
    """The time-series and basin figures share the compute budget of one request: past it
    they answer a 422 naming the field that sizes the work (periods, n_phi), soon after the
    budget, never a hang."""
    import time

    from app import schemas_simulate

    monkeypatch.setattr(schemas_simulate, "REQUEST_WALL_SECONDS", 0.05)
    stiff = {**MODEL, "kappa": 1e9}  # ~5000 mesh cycles per revolution: seconds of work
    cases = [("/v1/plots/time-series", {"model": stiff, "stiffness": "finite", "initial": "plc",
                                        "periods": 200, "transient_periods": 2000}, "periods",
              200),
             ("/v1/plots/basins", {"model": {**MODEL, "epsilon": 1.0}, "n_phi": 12, "n_psi": 12,
                                   "periods": 20, "transient_periods": 60}, "n_phi", 12)]
    for path, body, field, value in cases:
        start = time.monotonic()
        r = client_module.post(path, json=body)
        assert time.monotonic() - start < 3.0, path
        assert r.status_code == 422, (path, r.text)
        (d,) = r.json()["detail"]
        assert (d["type"], d["field"], d["value"]) == ("domain_error", field, value)
        assert "compute budget" in d["rule"] and "POST /v1/jobs" in d["rule"]


def test_series_data_is_bounded_by_its_budget():
    """The runs of a figure are bounded by one wall-clock budget (from the silent state, a
    stiff finite mesh stays in contact: ~10^7 contact cycles, seconds of work)."""
    from solver.simulate import WallClockExceeded

    with pytest.raises(WallClockExceeded):
        plots.series_data(Model(**{**MODEL, "kappa": 1e9}), "plc", m=1, stiffness="finite",
                          periods=200,
                          transient_periods=2000, wall_seconds=0.05)


def test_png_is_the_drawn_canvas_pixel_for_pixel():
    """render() encodes the canvas it drew (one draw); savefig would give the same pixels."""
    data = plots.existence_data(Model(**MODEL), (1, 2), None, None, 12)
    body, pts = plots.render(plots.existence_figure(data, 400), "png")
    again = plots.existence_figure(data, 400)
    assert plots.point_fractions(again) == pts
    again.figure.set_layout_engine("none")
    buf = io.BytesIO()
    again.figure.savefig(buf, format="png", dpi=again.figure.dpi)
    assert np.array_equal(_png(body), _png(buf.getvalue()))


def test_large_sweeps_are_one_embedded_image_in_svg():
    """A sweep at its size cap (10^5 points) drew 10^5 vector cells into a 20 MB SVG in over
    10 s; beyond RASTER_ABOVE points the cells (or markers) are one embedded image, small
    sweeps stay vector."""
    g = 320
    xs, ys = np.meshgrid(np.arange(1.0, g + 1), np.arange(1.0, g + 1))
    pts = np.column_stack([xs.ravel(), ys.ravel(), np.sin(xs.ravel() / 9) + ys.ravel() / g])
    big = plots.sweep_data(pts, "x", "y", "z", contours=(0.5,))
    small = plots.sweep_data(pts[:12], "x", "y", "z")
    assert big.grid and big.z.size > plots.RASTER_ABOVE >= small.z.size
    for data, raster in ((big, True), (small, False)):
        fig = plots.sweep_figure(data, 400).figure
        assert fig.axes[0].collections[0].get_rasterized() is raster
    body, _ = plots.render(plots.sweep_figure(big, 2400), "svg")
    assert body.startswith(b"<?xml") and b"<image" in body and len(body) < 4_000_000


def test_sweep_values_beyond_1e150_are_a_422_naming_the_point(client_module):
    """x, y, z of +-1e308 overflowed the colour scale and axis limits (a 500); values are
    bounded at 1e150 in the schema."""
    body = {**SWEEP, "points": [{"x": 1e308, "y": 1e-5, "z": 1.0}, {"x": 1e-4, "y": -1e308,
                                                                  "z": 1e308}]}
    r = client_module.post("/v1/plots/sweep", json=body)
    assert r.status_code == 422, r.text
    fields = {d["field"]: d for d in r.json()["detail"]}
    assert {"points.0.x", "points.1.y", "points.1.z"} <= set(fields)
    assert fields["points.0.x"]["value"] == 1e308
    assert fields["points.0.x"]["rule"].startswith("Input should be less than or equal to 1000")


def test_sweep_at_the_value_bounds_and_on_log_axes_draws(client_module):
    """The extremes the schema admits draw: +-1e150 on linear axes, and on log axes values
    from subnormal to 1e150 (below LOG_FLOOR they are left out like values <= 0: subnormal
    values overflowed matplotlib's log tick locator, a 500)."""
    big, tiny = plots.SWEEP_LIMIT, 5e-324
    linear = {**SWEEP, "points": [{"x": -big, "y": -big, "z": -big}, {"x": big, "y": big,
                                                                      "z": big}],
              "contours": [0.0, big], "point": [big, -big]}
    log = {**SWEEP, "x_axis": {"name": "x", "log": True}, "y_axis": {"name": "y", "log": True},
           "z_axis": {"name": "z", "log": True}, "contours": [tiny],
           "points": [{"x": tiny, "y": tiny, "z": tiny}, {"x": big, "y": big, "z": big},
                      {"x": 1.0, "y": 2.0, "z": 3.0}], "point": [tiny, big]}
    single = {**log, "points": [{"x": 1.0, "y": 1.0, "z": tiny}]}
    for body in (linear, log, single):
        for fmt in ("png", "svg"):
            r = client_module.post(f"/v1/plots/sweep?format={fmt}", json=body)
            assert r.status_code == 200, (fmt, r.text)


def test_sweep_labels_are_drawn_literally(client_module):
    """Axis names, units and the title are user text: a "$" started matplotlib's mathtext and a
    malformed one ("$\\frac{") failed the draw (a 500); they are drawn as given."""
    body = {**SWEEP, "x_axis": {"name": "$\\frac{", "unit": "$"}, "y_axis": {"name": "^_$x$$"},
            "z_axis": {"name": "cost $", "unit": "$\\undefined$"}, "title": "$$$ \\"}
    for fmt in ("png", "svg"):
        r = client_module.post(f"/v1/plots/sweep?format={fmt}", json=body)
        assert r.status_code == 200, (fmt, r.text)
    data = plots.sweep_data(np.array([[1.0, 1.0, 1.0], [2.0, 1.0, 2.0], [1.0, 2.0, 3.0],
                                      [2.0, 2.0, 4.0]]), "a $x$", "b", "c", title="$t$")
    fig = plots.sweep_figure(data).figure
    assert fig.axes[0].get_xlabel() == "a $x$" and fig.axes[0].get_title() == "$t$"
    assert fig.axes[0].xaxis.label.get_parse_math() is False


def test_series_labels_are_truthful_and_orbits_distinguishable():
    """Issue 14: 'from the silent (PLC) state' for a pump that has none, 'in of phase', and two
    unstable orbits both drawn in black."""
    from solver.model import Model
    from solver.plc import analyse_plc

    from app.plots import series_data

    rattling = Model(1e-4, 1e3, 1e-4, 8e-5, 0.2)  # epsilon above epsilon_crit: no silent state
    assert not bool(analyse_plc(rattling).silent)
    label = series_data(rattling, initial="plc", periods=1, points=100).runs[0].label
    assert "silent" not in label.replace("no silent state", "") and "no silent state" in label
    silent = Model(1e-4, 1e3, 1e-4, 2e-5, 0.2)
    assert series_data(silent, initial="plc", periods=1, points=100).runs[0].label == \
        "From the silent (PLC) state"
    runs = series_data(silent, initial="orbit", m=1, periods=1, points=100).runs
    labels = [r.label for r in runs]
    assert labels == ["P(1,1,0) out of phase (unstable)", "P(1,1,0) in phase (inadmissible)"]
    assert len({(r.colour, r.style) for r in runs}) == len(runs)
