"""export_bearing: STL per part, GLB of the assembly, pictures; nothing half-written (issue 3)."""

import json
import math
from dataclasses import replace

import pytest
import trimesh

from cases import Case, CaseError, builtin_case, paper_6205
from meshes import export_bearing

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    folder = tmp_path_factory.mktemp("mesh")
    return folder, export_bearing(builtin_case("two-defects-20deg"), folder)


def test_the_expected_files_and_nothing_else(written):
    folder, paths = written
    names = sorted(p.name for p in paths)
    expected = ["balls.stl", "bearing.glb", "bearing.png", "cage.stl", "inner_ring.stl", "notch_1.png",
                "notch_2.png", "notches.json", "outer_ring.stl"]
    assert names == expected
    assert sorted(p.name for p in folder.iterdir()) == expected  # no temporary files left


def test_stl_parts_are_watertight_millimetre_solids(written):
    folder, _ = written
    ring = trimesh.load(folder / "outer_ring.stl")
    assert ring.is_watertight and ring.volume > 0
    assert ring.extents == pytest.approx([52.0, 52.0, 15.0], abs=5e-3)  # polygonal circles
    assert len(trimesh.load(folder / "balls.stl").split(only_watertight=True)) == 9


def test_glb_holds_the_four_parts_in_metres(written):
    folder, _ = written
    scene = trimesh.load(folder / "bearing.glb")
    assert sorted(scene.geometry) == ["balls", "cage", "inner_ring", "outer_ring"]
    assert scene.extents == pytest.approx([0.052, 0.052, 0.015], abs=5e-6)  # polygonal circles


def test_pictures_are_pngs(written):
    folder, _ = written
    for name in ("bearing.png", "notch_1.png", "notch_2.png"):
        payload = (folder / name).read_bytes()
        assert payload.startswith(PNG_SIGNATURE) and len(payload) > 20_000, name


def test_summary_reports_the_measured_notches(written):
    folder, _ = written
    summary = json.loads((folder / "notches.json").read_text())
    assert [round(n["spec"]["angle_deg"], 6) for n in summary["notches"]] == [0.0, 20.0]
    for notch in summary["notches"]:
        assert notch["measured"]["width_mm"] == pytest.approx(notch["spec"]["width_mm"], rel=0.02)
        assert notch["measured"]["depth_mm"] == pytest.approx(notch["spec"]["depth_mm"], rel=0.02)
        assert math.isclose(notch["measured"]["angle_deg"], notch["spec"]["angle_deg"], abs_tol=0.02)


def test_a_bearing_that_cannot_be_built_leaves_nothing(tmp_path):
    base = builtin_case("single-defect")
    narrow = replace(paper_6205().geometry, ring_width_m=10e-3)  # valid for cases, narrower than the cage
    case = Case(base.name, narrow, base.operating, base.defects, base.simulation)
    out = tmp_path / "out"
    with pytest.raises(CaseError, match=r"geometry.ring_width_mm: 10 is outside the allowed range \(11.91, inf\)"):
        export_bearing(case, out)
    assert not out.exists()
