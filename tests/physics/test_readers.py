"""Readers: offsets CSV, offsets JSON, STL and the read_hull dispatcher."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import trimesh

from hullab.physics.hull.readers import read_hull, read_offsets_csv, read_offsets_json, read_stl
from hullab.physics.hull.types import HullError

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"

CSV = """x_m,y_m,z_m
0,0,0
0,1,0
0,1,1
2,0,0
2,1,0
2,1,1
4,0,0
4,1,0
4,1,1
"""


def section_area(s, t: float) -> float:
    """Independent area below z = t: 2 * integral of y dz along the polyline (exact, piecewise linear)."""
    a = 0.0
    for ya, yb, za, zb in zip(s.y[:-1], s.y[1:], s.z[:-1], s.z[1:]):
        if zb <= za or za >= t:
            continue
        zt = min(zb, t)
        yt = ya + (yb - ya) * (zt - za) / (zb - za)
        a += 0.5 * (ya + yt) * (zt - za)
    return 2.0 * a


def volume(h, t: float) -> float:
    return float(np.trapezoid([section_area(s, t) for s in h.sections], h.x))


def csv_err(text: str) -> HullError:
    with pytest.raises(HullError) as e:
        read_offsets_csv(text, "t")
    return e.value


# ---------------------------------------------------------------------------------- CSV

def test_csv_reads_box():
    """Reference: hand-written 3-station box 4 x 2 x 1 m; volume at T = 0.5 is L B T = 4 (exact)."""
    h = read_offsets_csv(CSV.encode(), "box")
    assert h.name == "box" and list(h.x) == [0.0, 2.0, 4.0]
    np.testing.assert_array_equal(h.sections[1].y, [0, 1, 1])
    assert volume(h, 0.5) == pytest.approx(4.0, rel=1e-12)


def test_csv_example_file_and_comments_keep_physical_line_numbers():
    """Reference: examples/box_offsets.csv (comment on line 1, header on line 2); a bad value on
    physical line 4 must be reported as line 4."""
    h = read_offsets_csv((EXAMPLES / "box_offsets.csv").read_bytes(), "ex")
    assert len(h.sections) == 5 and h.max_half_breadth == 0.5
    text = "# comment\nx_m,y_m,z_m\n0,0,0\n0,abc,0\n"
    e = csv_err(text)
    assert e.location == "line 4, column y_m" and e.reason == "not a number: 'abc'"


@pytest.mark.parametrize("line,bad,column,reason", [
    (7, "2,abc,0", "y_m", "not a number: 'abc'"),
    (7, "2,nan,0", "y_m", "NaN"),
    (7, "2,-0.1,0", "y_m", "negative half-breadth -0.1 m"),
    (7, "2,1,inf", "z_m", "not finite: 'inf'"),
    (7, "x,1,0", "x_m", "not a number: 'x'"),
    (7, "2,,0", "y_m", "empty value"),
])
def test_csv_bad_values_name_line_and_column(line, bad, column, reason):
    """Reference: error contract 'line N, column C' (header = line 1)."""
    rows = CSV.splitlines()
    rows[line - 1] = bad
    e = csv_err("\n".join(rows))
    assert e.location == f"line {line}, column {column}" and e.reason == reason


@pytest.mark.parametrize("header,word", [
    ("x_m,y_m,z_m,comment", "unknown column(s) 'comment'"),
    ("x_m,y_m", "missing column(s) 'z_m'"),
    ("x,y_m,z_m", "unknown column(s) 'x'"),
    ("x_m,y_m,y_m", "duplicate column(s) 'y_m'"),
])
def test_csv_header_errors(header, word):
    """Reference: header must be exactly x_m, y_m, z_m (decision: extra columns are errors)."""
    e = csv_err(header + "\n0,0,0\n")
    assert e.location == "line 1 (header)" and word in e.reason


def test_csv_column_order_is_free():
    """Reference: same box with columns z_m,x_m,y_m gives identical stations (exact)."""
    rows = [r.split(",") for r in CSV.splitlines()]
    text = "\n".join(",".join([r[2], r[0], r[1]]) for r in rows)
    a, b = read_offsets_csv(CSV, "a"), read_offsets_csv(text, "b")
    for sa, sb in zip(a.sections, b.sections):
        np.testing.assert_array_equal(sa.y, sb.y) and np.testing.assert_array_equal(sa.z, sb.z)


def test_csv_wrong_field_count():
    """Reference: each row must have as many values as the header."""
    e = csv_err(CSV.replace("2,1,0\n", "2,1,0,9\n", 1))
    assert e.location == "line 6" and "expected 3 values, got 4" in e.reason


def test_csv_station_rows_must_be_contiguous():
    """Reference: rule 'rows of a station are contiguous'; the returning row is named."""
    e = csv_err(CSV + "0,2,2\n")
    assert e.location == "line 11, column x_m" and "already appeared (line 2 to line 4)" in e.reason


def test_csv_points_out_of_order_name_the_row():
    """Reference: validate_sections mapped back to CSV lines: z going down on line 6."""
    e = csv_err(CSV.replace("2,1,0\n2,1,1\n", "2,1,1\n2,1,0.5\n"))
    assert e.location == "line 7, column z_m" and "out of order" in e.reason


def test_csv_station_with_one_point_and_too_few_stations():
    """Reference: rules 'at least 2 points per station' and 'at least 3 stations'."""
    e = csv_err("x_m,y_m,z_m\n0,0,0\n0,1,1\n1,1,0\n2,0,0\n2,1,1\n")
    assert e.location == "lines 4-4 (station x = 1 m)" and "1 point(s)" in e.reason
    e = csv_err("x_m,y_m,z_m\n0,0,0\n0,1,1\n1,0,0\n1,1,1\n")
    assert e.location == "file" and "at least 3 stations" in e.reason


def test_csv_repeated_point_is_merged_and_empty_file_rejected():
    """Reference: documented decision, an exact repeat on the next row is merged silently."""
    h = read_offsets_csv(CSV.replace("2,1,1\n", "2,1,1\n2,1,1\n"), "t")
    assert len(h.sections[1].y) == 3
    assert csv_err("").location == "file"
    assert csv_err("x_m,y_m,z_m\n").reason == "no data rows after the header"


def test_csv_duplicate_station_is_contiguity_error_and_self_intersection_names_line():
    """Reference: a flat bottom listed inward overlaps the keel line: named at its row."""
    e = csv_err(CSV.replace("2,0,0\n2,1,0\n", "2,1,0\n2,0,0\n"))
    assert e.location == "line 6, column y_m" and "self-intersecting" in e.reason


# ---------------------------------------------------------------------------------- JSON

def test_roundtrip_csv_to_dict_json_reader_equal():
    """Reference: CSV -> Hull -> to_dict -> JSON text -> JSON reader: identical stations (exact)."""
    a = read_offsets_csv(CSV, "rt")
    b = read_offsets_json(json.dumps(a.to_dict()), "rt")
    assert len(a.sections) == len(b.sections)
    for sa, sb in zip(a.sections, b.sections):
        assert sa.x == sb.x
        np.testing.assert_array_equal(sa.y, sb.y)
        np.testing.assert_array_equal(sa.z, sb.z)
    assert b.metadata["source_format"] == "json"


def test_json_point_list_equals_csv():
    """Reference: the point-list layout is the CSV's rows as objects: identical stations."""
    rows = [r.split(",") for r in CSV.splitlines()[1:]]
    pts = [{"x_m": float(x), "y_m": float(y), "z_m": float(z)} for x, y, z in rows]
    a, b = read_offsets_csv(CSV, "a"), read_offsets_json(json.dumps(pts).encode(), "b")
    for sa, sb in zip(a.sections, b.sections):
        np.testing.assert_array_equal(sa.y, sb.y)


def test_json_example_file():
    """Reference: examples/box_offsets.json, box 4 x 1 x 0.6: volume at 0.3 m = 1.2 m^3 (exact)."""
    h = read_offsets_json((EXAMPLES / "box_offsets.json").read_bytes(), "")
    assert h.name == "box 4 x 1 x 0.6 m"
    assert volume(h, 0.3) == pytest.approx(1.2, rel=1e-12)


def _doc():
    return {"name": "b", "stations": [{"x_m": float(x), "y_m": [0.0, 1.0, 1.0], "z_m": [0.0, 0.0, 1.0]}
                                      for x in range(5)]}


@pytest.mark.parametrize("mutate,location,reason", [
    (lambda d: d["stations"][3]["y_m"].__setitem__(2, float("nan")), "stations[3].y_m[2]", "NaN"),
    (lambda d: d["stations"][3]["y_m"].__setitem__(2, "1"), "stations[3].y_m[2]", "not a number: '1'"),
    (lambda d: d["stations"][1]["y_m"].__setitem__(1, -0.2), "stations[1].y_m[1]", "negative half-breadth -0.2 m"),
    (lambda d: d["stations"][2].__setitem__("z_m", [0.0, 1.0, 0.5]), "stations[2].z_m[2]", "out of order"),
    (lambda d: d["stations"][2].__setitem__("z_m", [0.0, 1.0]), "stations[2]", "y_m has 3 values but z_m has 2"),
    (lambda d: d["stations"][0].__setitem__("y", []), "stations[0]", "unknown key(s) 'y'"),
    (lambda d: d["stations"][4].pop("x_m"), "stations[4]", "missing key 'x_m'"),
    (lambda d: d.__setitem__("units", "mm"), "json", "unknown key(s) 'units'"),
    (lambda d: d["stations"][4].__setitem__("x_m", 1.0), "stations[4].x_m", "duplicate station x = 1 m"),
    (lambda d: d["stations"][4].__setitem__("x_m", True), "stations[4].x_m", "not a number: True"),
])
def test_json_errors_name_the_path(mutate, location, reason):
    """Reference: error contract, JSON paths as in Hull.to_dict()."""
    d = _doc()
    mutate(d)
    with pytest.raises(HullError) as e:
        read_offsets_json(json.dumps(d), "t")
    assert e.value.location == location and reason in e.value.reason


def test_json_syntax_and_point_list_errors():
    """Reference: syntax errors carry line/column; point-list errors name '[i].field'."""
    with pytest.raises(HullError) as e:
        read_offsets_json(b'{"stations": [', "t")
    assert e.value.location == "json" and "line 1" in e.value.reason
    pts = [{"x_m": 0, "y_m": 0, "z_m": 0}, {"x_m": 0, "y_m": -1, "z_m": 1}]
    with pytest.raises(HullError) as e:
        read_offsets_json(json.dumps(pts), "t")
    assert e.value.location == "[1].y_m"
    pts = [{"x_m": x, "y_m": y, "z_m": z} for x in (0, 1, 2) for y, z in ((0, 0), (1, 1))]
    pts[3]["z_m"] = -1
    with pytest.raises(HullError) as e:
        read_offsets_json(json.dumps(pts), "t")
    assert e.value.location == "[3].z_m" and "out of order" in e.value.reason


# ---------------------------------------------------------------------------------- dispatcher

def test_read_hull_dispatch_and_errors():
    """Reference: formats offsets_csv/json/stl; unknown format -> 'format'; unknown unit ->
    'units'; offsets in mm are the same hull at 1/1000 of every coordinate (exact)."""
    metres = read_hull(CSV.encode(), "offsets_csv", "a")
    assert len(metres.sections) == 3
    with pytest.raises(HullError) as e:
        read_hull(CSV.encode(), "iges", "a")
    assert e.value.location == "format"
    with pytest.raises(HullError) as e:
        read_hull(CSV.encode(), "offsets_csv", "a", units="ft")
    assert e.value.location == "units"
    mm = read_hull(CSV.encode(), "offsets_csv", "a", units="mm")
    for a, b in zip(metres.sections, mm.sections):
        assert b.x == pytest.approx(a.x * 1e-3, rel=1e-15)
        np.testing.assert_allclose(b.y, a.y * 1e-3, rtol=1e-15)
        np.testing.assert_allclose(b.z, a.z * 1e-3, rtol=1e-15)
    assert mm.metadata["units"] == "mm" and any("mm" in w for w in mm.metadata["warnings"])


# ---------------------------------------------------------------------------------- STL

def box_mesh(extents=(4.0, 1.0, 0.6), offset=(2.0, 0.0, 0.3)) -> trimesh.Trimesh:
    m = trimesh.creation.box(extents=extents)
    m.apply_translation(offset)
    return m


def test_stl_box_binary_and_ascii():
    """Reference: trimesh box 4 x 1 x 0.6: half-breadth 0.5 and depth 0.6 at every station
    (exact); volume at 0.3 m = (1 - 2*5e-4) * 4 * 1 * 0.3 (end inset, rel 1e-9)."""
    m = box_mesh()
    for data in (m.export(file_type="stl"), m.export(file_type="stl_ascii").encode()):
        h = read_stl(data, "box", n_stations=11)
        assert len(h.sections) == 11 and h.metadata["warnings"] == []
        for s in h.sections:
            np.testing.assert_allclose(s.y, [0.0, 0.5, 0.5, 0.0], atol=1e-12)
            np.testing.assert_allclose(s.z, [0.0, 0.0, 0.6, 0.6], atol=1e-12)
        assert volume(h, 0.3) == pytest.approx((1 - 1e-3) * 1.2, rel=1e-9)
    h = read_hull((EXAMPLES / "box_hull.stl").read_bytes(), "stl", "ex")
    assert h.max_half_breadth == pytest.approx(0.5)


def test_stl_units_and_z_shift():
    """Reference: the same box in mm with its keel at z = -300 mm: metres, keel on z = 0, shift 0.3 m."""
    m = box_mesh((4000.0, 1000.0, 600.0), (2000.0, 0.0, 0.0))
    h = read_stl(m.export(file_type="stl"), "mm", units="mm")
    assert h.max_half_breadth == pytest.approx(0.5) and h.depth == pytest.approx(0.6)
    assert h.metadata["z_shift_m"] == pytest.approx(0.3)
    assert h.x[0] == pytest.approx(0.002) and h.x[-1] == pytest.approx(3.998)
    with pytest.raises(HullError) as e:
        read_stl(m.export(file_type="stl"), "x", units="inch")
    assert e.value.location == "units"


def test_stl_v_prism_sections():
    """Reference: prism with V section keel (0,0), deck edges (+-0.5, 0.5): half-breadth at z = 0.25 is
    0.25 (linear interpolation, 1e-12); area 0.25 m^2 per station below the deck."""
    prof = np.array([[0.0, 0.0], [0.5, 0.5], [-0.5, 0.5]])
    verts = np.array([[x, y, z] for x in (0.0, 3.0) for y, z in prof])
    faces = np.array([[0, 2, 1], [3, 4, 5], [0, 1, 4], [0, 4, 3], [1, 2, 5], [1, 5, 4], [2, 0, 3], [2, 3, 5]])
    m = trimesh.Trimesh(verts, faces)
    h = read_stl(m.export(file_type="stl"), "v", n_stations=5)
    for s in h.sections:
        assert np.interp(0.25, s.z, s.y) == pytest.approx(0.25, abs=1e-12)
        assert section_area(s, 0.5) == pytest.approx(0.25, rel=1e-12)


def test_stl_one_missing_triangle_is_repaired_with_warning():
    """Reference: trimesh.repair.fill_holes fills a single-triangle hole: result equals the box."""
    m = box_mesh()
    m.update_faces(np.arange(1, len(m.faces)))
    assert not m.is_watertight
    h = read_stl(m.export(file_type="stl"), "holed")
    assert any("filled" in w for w in h.metadata["warnings"])
    assert h.max_half_breadth == pytest.approx(0.5)


def test_stl_open_deck_is_rejected():
    """Reference: a subdivided box without its deck (many open edges) cannot be repaired."""
    m = box_mesh().subdivide().subdivide()
    top = np.all(m.vertices[m.faces][:, :, 2] > 0.6 - 1e-9, axis=1)
    m.update_faces(~top)
    with pytest.raises(HullError) as e:
        read_stl(m.export(file_type="stl"), "open")
    assert e.value.location == "file" and "not watertight" in e.value.reason and "open edges" in e.value.reason


def test_stl_inconsistent_winding_is_repaired():
    """Reference: flipping 3 faces makes winding inconsistent; fix_winding restores it: same sections."""
    m = box_mesh()
    f = m.faces.copy()
    f[[0, 4, 7]] = f[[0, 4, 7]][:, ::-1]
    bad = trimesh.Trimesh(m.vertices, f, process=False)
    assert not bad.is_winding_consistent
    h = read_stl(bad.export(file_type="stl"), "flipped")
    assert any("winding" in w for w in h.metadata["warnings"])
    assert volume(h, 0.3) == pytest.approx((1 - 1e-3) * 1.2, rel=1e-9)


def test_stl_half_hull_open_and_closed():
    """Reference: the port half of the box (y in [0, 0.5]), open at y = 0 or closed there,
    mirrored: half-breadth 0.5, volume as the full box (rel 1e-9)."""
    half = box_mesh((4.0, 0.5, 0.6), (2.0, 0.25, 0.3))
    h = read_stl(half.export(file_type="stl"), "closed half", half_hull=True)
    assert volume(h, 0.3) == pytest.approx((1 - 1e-3) * 1.2, rel=1e-9)
    on_plane = np.all(half.vertices[half.faces][:, :, 1] < 1e-12, axis=1)
    open_half = trimesh.Trimesh(half.vertices, half.faces[~on_plane], process=False)
    h = read_stl(open_half.export(file_type="stl"), "open half", half_hull=True)
    assert h.max_half_breadth == pytest.approx(0.5)
    assert volume(h, 0.3) == pytest.approx((1 - 1e-3) * 1.2, rel=1e-9)


def test_stl_half_hull_crossing_centre_plane_and_asymmetric_full_hull():
    """Reference: a 'half' that reaches y < 0 and a full hull off the centre plane are rejected."""
    with pytest.raises(HullError) as e:
        read_stl(box_mesh().export(file_type="stl"), "x", half_hull=True)
    assert "port half" in e.value.reason
    with pytest.raises(HullError) as e:
        read_stl(box_mesh(offset=(2.0, 0.5, 0.3)).export(file_type="stl"), "x")
    assert "not symmetric" in e.value.reason


def test_stl_garbage_and_empty():
    """Reference: non-STL bytes and empty data are HullError('file'), never another exception."""
    for data in (b"", b"this is not an stl file at all", b"\x00" * 84):
        with pytest.raises(HullError) as e:
            read_stl(data, "x")
        assert e.value.location == "file"


def wigley_mesh(L=4.0, B=0.4, T=0.25, nx=61, nz=21, x0=0.1, x1=3.9) -> trimesh.Trimesh:
    """Closed Wigley mesh between x0 and x1 (flat end caps, deck at T), built from the formula
    directly, independent of the generators."""
    xs = np.linspace(x0, x1, nx)
    zs = np.linspace(0, T, nz)
    X, Z = np.meshgrid(xs, zs, indexing="ij")
    Y = 0.5 * B * (1 - ((X - L / 2) / (L / 2)) ** 2) * (1 - ((T - Z) / T) ** 2)
    port = np.column_stack([X.ravel(), Y.ravel(), Z.ravel()])
    verts = np.vstack([port, port * [1, -1, 1]])
    idx = np.arange(nx * nz).reshape(nx, nz)
    off = nx * nz
    faces = []
    for i in range(nx - 1):
        for k in range(nz - 1):
            a, b, c, d = idx[i, k], idx[i + 1, k], idx[i + 1, k + 1], idx[i, k + 1]
            faces += [[a, b, c], [a, c, d], [a + off, c + off, b + off], [a + off, d + off, c + off]]
        p, q = idx[i, -1], idx[i + 1, -1]
        faces += [[p, q, q + off], [p, q + off, p + off]]
    for i in (0, nx - 1):  # end caps
        for k in range(nz - 1):
            p0, p1 = idx[i, k], idx[i, k + 1]
            faces += [[p0, p0 + off, p1 + off], [p0, p1 + off, p1]]
    return trimesh.Trimesh(verts, np.array(faces))


def test_stl_wigley_mesh_volume():
    """Reference: Wigley section area (2/3) B T (1 - xi^2) integrated analytically from x0 = 0.1
    to x1 = 3.9 m (docs/notes/stability.md section 4); sliced from a 61 x 21 mesh with 41
    stations: within 0.5 %."""
    L, B, T, x0, x1 = 4.0, 0.4, 0.25, 0.1, 3.9
    m = wigley_mesh(L, B, T, x0=x0, x1=x1)
    h = read_stl(m.export(file_type="stl"), "wigley")
    xi = lambda x: (x - L / 2) / (L / 2)  # noqa: E731
    prim = lambda x: x - (L / 2) * xi(x) ** 3 / 3  # noqa: E731  integral of (1 - xi^2) dx
    exact = 2 / 3 * B * T * (prim(x1) - prim(x0))
    assert volume(h, T) == pytest.approx(exact, rel=5e-3)
    mid = h.sections[20]
    assert mid.x == pytest.approx(2.0) and mid.y.max() == pytest.approx(0.2, rel=1e-3)
    assert len(mid.y) <= 32
