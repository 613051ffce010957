"""`--format hdf5`: history.h5 of `guideway run` and modes.h5 of `guideway
modes`, read back with h5py (python3-h5py), hold the CSV and JSON files'
numbers: every value of every history, rounded as the CSV rounds it, is the
CSV's; the frequencies are modes.json's to the last bit."""

import json
import tomllib

import numpy as np
import pytest

from conftest import SEED, SOURCE, STEPS, read_csv, run_cli

h5py = pytest.importorskip("h5py")

TABLES = {
    "history": "history.csv",
    "history_moving_load": "history_moving_load.csv",
    "history_static": "history_static.csv",
    "history_forces": "history_forces.csv.gz",
    "history_forces_moving_load": "history_forces_moving_load.csv.gz",
    "history_forces_static": "history_forces_static.csv.gz",
    "scm_forces": "scm_forces.csv.gz",
}


@pytest.fixture(scope="module")
def hdf5_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("hdf5") / "seed"
    run_cli("run", SEED, "--steps", STEPS, "--out", out, "--no-plots", "--quiet", "--frames", "0",
            "--format", "hdf5")
    return out


def rounded(values, digits):
    return [float(f"{v:.{digits}g}") for v in values]


# An EMS vehicle's levitation and guidance magnets, as ems_magnets.csv and
# ems_guidance_magnets.csv hold them.
EMS_TABLES = {
    "ems_magnets": "ems_magnets.csv",
    "ems_guidance_magnets": "ems_guidance_magnets.csv",
}


@pytest.fixture(scope="module")
def ems_hdf5_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("hdf5_ems") / "ems"
    run_cli("run", SOURCE / "examples" / "ems_shanghai_girder.toml", "--steps", STEPS, "--out", out,
            "--no-plots", "--quiet", "--frames", "0", "--format", "hdf5")
    return out


@pytest.mark.parametrize("group", sorted(TABLES))
def test_every_history_is_the_csv_one(hdf5_run, group):
    assert_table_is_the_csv(hdf5_run, group, TABLES[group])


@pytest.mark.parametrize("group", sorted(EMS_TABLES))
def test_every_ems_magnet_history_is_the_csv_one(ems_hdf5_run, group):
    assert_table_is_the_csv(ems_hdf5_run, group, EMS_TABLES[group], digits=10)
    with h5py.File(ems_hdf5_run / "history.h5", "r") as f:
        assert set(EMS_TABLES) <= set(f)
        assert set(f[group]["values"].attrs["units"]) == {"mm", "a", "v", "kn"}


def assert_table_is_the_csv(run, group, csv, digits=6):
    header, rows = read_csv(run / csv)
    columns = np.array(rows).T
    with h5py.File(run / "history.h5", "r") as f:
        time, values = f[group]["time"], f[group]["values"]
        assert time.attrs["units"] == "s"
        assert list(values.attrs["columns"]) == header[1:]
        names, units = list(values.attrs["names"]), list(values.attrs["units"])
        assert [f"{n}_{u}" for n, u in zip(names, units)] == header[1:]
        assert values.shape == (len(rows), len(header) - 1) == (STEPS + 1, len(header) - 1)
        assert rounded(time[:], 10) == list(columns[0])
        data = values[:]
    for c in range(data.shape[1]):
        assert rounded(data[:, c], digits) == list(columns[c + 1]), header[c + 1]


def test_units_name_what_the_columns_are(hdf5_run):
    with h5py.File(hdf5_run / "history.h5", "r") as f:
        assert set(f) == set(TABLES)
        units = dict(zip(f["history"]["values"].attrs["names"], f["history"]["values"].attrs["units"]))
        assert units["bridge.uz"] == "m"
        assert units["bridge.uz_acceleration"] == "m/s2"
        forces = f["history_forces"]["values"].attrs
        assert dict(zip(forces["names"], forces["units"]))["girder_midspan.My"] == "Nm"
        assert set(f["scm_forces"]["values"].attrs["units"]) == {"N", "m"}


def test_python_write_gives_the_programs_hdf5(hdf5_run, seed_run, tmp_path):
    out = tmp_path / "py"
    seed_run.write(out, plots=False, format="hdf5")
    with h5py.File(out / "history.h5", "r") as mine, h5py.File(hdf5_run / "history.h5", "r") as cli:
        assert set(mine) == set(cli)
        for group in cli:
            assert np.array_equal(mine[group]["values"][:], cli[group]["values"][:]), group
            assert list(mine[group]["values"].attrs["columns"]) == list(cli[group]["values"].attrs["columns"])
    with pytest.raises(ValueError):
        seed_run.write(tmp_path / "bad", format="netcdf")


def test_csv_alone_by_default(tmp_path):
    out = tmp_path / "csv"
    run_cli("run", SEED, "--steps", 2, "--out", out, "--no-plots", "--quiet", "--frames", "0")
    assert not (out / "history.h5").exists()
    assert (out / "history.csv").exists()


def test_modes_h5_holds_the_frequencies_shapes_and_nodes(tmp_path):
    out = tmp_path / "modes"
    case = SOURCE / "examples" / "portal_frame.toml"
    printed = run_cli("modes", case, "--out", out, "--format", "hdf5").stdout
    assert "modes.h5" in printed
    written = json.loads((out / "modes.json").read_text())
    header, rows = read_csv(out / "modes.csv")
    with h5py.File(out / "modes.h5", "r") as f:
        modes = f["modes"]
        frequencies = list(modes["frequency_hz"][:])
        assert modes["frequency_hz"].attrs["units"] == "Hz"
        shapes, ids, xyz = modes["shapes"][:], modes["node_ids"][:], modes["node_coordinates"][:]
        assert list(modes["shapes"].attrs["dofs"]) == ["ux", "uy", "uz", "rx", "ry", "rz"]
        assert list(modes["critical_speed_kmh"][:]) == written["critical_speed_kmh"]
    assert frequencies == written["frequencies_hz"]
    assert rounded(frequencies, 10) == [row[header.index("frequency_hz")] for row in rows]
    assert shapes.shape == (len(frequencies), len(ids), 6)
    nodes = tomllib.loads(case.read_text())["nodes"]
    assert list(ids) == [n[0] for n in nodes]
    assert xyz.tolist() == [list(map(float, n[1:])) for n in nodes]
    # Each shape scaled to a largest translation of 1 (results/mode_summary).
    for shape in shapes:
        assert np.abs(shape[:, :3]).max() == pytest.approx(1.0, abs=1e-12)


@pytest.mark.parametrize("command", ["run", "modes"])
def test_an_unknown_format_is_a_command_line_error(tmp_path, command):
    case = SOURCE / "examples" / "portal_frame.toml"
    done = run_cli(command, case, "--format", "netcdf", "--out", tmp_path / "x", check=False)
    assert done.returncode == 2
    assert "--format: netcdf not in {csv,hdf5}" in done.stderr
    assert not (tmp_path / "x").exists()
