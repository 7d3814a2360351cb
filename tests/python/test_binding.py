"""The ctypes binding: ABI check, presets, status names, error paths."""

import ctypes
import dataclasses

import numpy as np
import pytest

import crpfb
from crpfb import _lib, binding
from crpfb import reference as ref


def test_abi_tag(any_lib):
    a = any_lib.abi
    assert a["version"] == _lib.ABI_VERSION == any_lib.version()
    assert a["real_size"] == (8 if any_lib.is_double else 4)
    assert a["config_size"] == ctypes.sizeof(binding._ConfigStruct)
    assert a["detector_size"] == any_lib.detector_size  # crpfb_detector is opaque: not mirrored
    assert a["result_size"] == ctypes.sizeof(any_lib.ResultStruct)
    assert a["max_threads"] >= 1


def test_abi_mismatch_refused(lib, monkeypatch):
    monkeypatch.setattr(_lib, "ABI_VERSION", _lib.ABI_VERSION + 1)
    with pytest.raises(crpfb.CrpfbAbiError, match="ABI version"):
        binding.Library(lib.path)


def test_struct_mismatch_refused(lib, monkeypatch):
    """A binding whose result mirror lacks its last field is refused on load,
    the error naming the struct and the field."""
    monkeypatch.setitem(_lib.MIRRORS, "crpfb_result", _lib.RESULT_SPEC[:-1])
    monkeypatch.setattr(_lib, "RESULT_SPEC", _lib.RESULT_SPEC[:-1])
    with pytest.raises(crpfb.CrpfbAbiError,
                       match=r"struct layout.*crpfb_result\.front_end_linear"):
        binding.Library(lib.path)


def test_missing_library(tmp_path):
    with pytest.raises(OSError, match="not found"):
        binding.Library(tmp_path / "nope.so")


@pytest.mark.parametrize("preset", ["sim1", "sim2", "sim3", "beyond_paper"])
def test_presets_are_the_references(lib, preset):
    """Every field of the C presets equals the reference model's (written from
    docs/spec.md §8), the seed included."""
    c = getattr(crpfb.Config, preset)(lib=lib).as_dict()
    r = getattr(ref.RefConfig, preset)()
    assert set(c) == {f.name for f in dataclasses.fields(r)}
    assert {k: getattr(r, k) for k in c} == c
    assert c["seed"] == 1
    assert crpfb.Config.default(lib=lib).as_dict() == crpfb.Config.sim2(lib=lib).as_dict()


def test_beyond_paper_overrides(lib):
    assert crpfb.Config.sim2(lib=lib, **crpfb.BEYOND_PAPER).as_dict() == \
        crpfb.Config.beyond_paper(lib=lib).as_dict()
    assert ref.RefConfig.sim2(**crpfb.BEYOND_PAPER) == ref.RefConfig.beyond_paper()


def test_config_overrides_and_crpf_detector(lib):
    cfg = crpfb.Config.sim2(lib=lib, filters=1, particles=400, prior=crpfb.PRIOR_FULL)
    assert (cfg.filters, cfg.particles, cfg.prior) == (1, 400, crpfb.PRIOR_FULL)
    assert cfg.window_length == 16 * 32
    with pytest.raises(TypeError):
        crpfb.Config.sim2(lib=lib, no_such_field=1)


def test_status_names(lib):
    for code, name in binding.STATUS_NAMES.items():
        assert lib.status_name(code) == name
    assert lib.status_name(-999) == "CRPFB_E_UNKNOWN"


@pytest.mark.parametrize("field,value,name", [
    ("sample_rate", 0.0, "CRPFB_E_SAMPLE_RATE"),
    ("sample_rate", float("nan"), "CRPFB_E_SAMPLE_RATE"),
    ("samples_per_sub", 0, "CRPFB_E_SAMPLES_PER_SUB"),
    ("subs_per_block", 0, "CRPFB_E_SUBS_PER_BLOCK"),
    ("blocks", 0, "CRPFB_E_BLOCKS"),
    ("filters", 0, "CRPFB_E_FILTERS"),
    ("particles", 0, "CRPFB_E_PARTICLES"),
    ("f_max", -100.0, "CRPFB_E_FREQ_RANGE"),
    ("c_min", 10.0, "CRPFB_E_CHIRP_RANGE"),     # condition 2 needs 0 in [c_min, c_max]
    ("prior", 7, "CRPFB_E_PRIOR"),
    ("sigma_v", -1.0, "CRPFB_E_SIGMA_V"),
])
def test_bad_config_raises_status(lib, field, value, name):
    cfg = crpfb.Config.sim2(lib=lib, **{field: value})
    with pytest.raises(crpfb.CrpfbError) as e:
        crpfb.Detector(cfg, threshold=np.inf)
    assert e.value.name == name
    assert name in str(e.value)
    with pytest.raises(crpfb.CrpfbError) as e:
        cfg.check()
    assert e.value.name == name


def test_q_zero_with_particles(lib):
    with pytest.raises(crpfb.CrpfbError) as e:
        crpfb.Detector(crpfb.Config.sim2(lib=lib, particles=4, q=0), threshold=np.inf)
    assert e.value.name == "CRPFB_E_Q"


def small_detector(lib, **kw):
    fields = dict(filters=8, subs_per_block=3, samples_per_sub=8)
    fields.update(kw)
    return crpfb.Detector(crpfb.Config.sim2(lib=lib, **fields), threshold=np.inf)


def test_process_errors(lib):
    det = small_detector(lib)
    n = det.window_length
    with pytest.raises(crpfb.CrpfbError) as e:
        det.filter_costs(0)
    assert e.value.name == "CRPFB_E_NO_RESULT"
    with pytest.raises(crpfb.CrpfbError) as e:
        det.process(np.zeros(n + 1, complex))
    assert e.value.name == "CRPFB_E_WINDOW_LENGTH"
    z = np.ones(n, complex)
    z[5] = np.nan
    with pytest.raises(crpfb.CrpfbError) as e:
        det.process(z)
    assert e.value.name == "CRPFB_E_NONFINITE_INPUT"
    z[5] = np.inf
    with pytest.raises(crpfb.CrpfbError) as e:
        det.process(z)
    assert e.value.name == "CRPFB_E_NONFINITE_INPUT"
    z[5] = 2 * binding.SAMPLE_MAX[lib.abi["real_size"]]
    with pytest.raises(crpfb.CrpfbError) as e:
        det.process(z)
    assert e.value.name == "CRPFB_E_INPUT_RANGE"
    res = det.process(np.ones(n, complex))
    with pytest.raises(crpfb.CrpfbError) as e:
        det.filter_costs(1)
    assert e.value.name == "CRPFB_E_ARGUMENT"
    with pytest.raises(crpfb.CrpfbError) as e:
        det.filter_trajectory(0, det.M)
    assert e.value.name == "CRPFB_E_ARGUMENT"
    with pytest.raises(crpfb.CrpfbError) as e:
        det.if_curve_raw(n - 1)
    assert e.value.name == "CRPFB_E_ARGUMENT"
    assert res.if_curve.size == n
    with pytest.raises(crpfb.CrpfbError) as e:
        det.set_threads(0)
    assert e.value.name == "CRPFB_E_THREADS"
    with pytest.raises(crpfb.CrpfbError) as e:
        det.set_threshold(float("nan"))
    assert e.value.name == "CRPFB_E_ARGUMENT"


def test_trajectory_refused_with_particles(lib):
    det = small_detector(lib, particles=4)
    det.process(np.ones(det.window_length, complex))
    with pytest.raises(crpfb.CrpfbError) as e:
        det.filter_trajectory(0, 0)
    assert e.value.name == "CRPFB_E_ARGUMENT"


def test_refused_window_leaves_result(lib):
    det = small_detector(lib)
    rng = np.random.default_rng(0)
    z = rng.standard_normal(det.window_length) + 1j * rng.standard_normal(det.window_length)
    r1 = det.process(z)
    costs = det.filter_costs(0)
    bad = z.copy()
    bad[-1] = np.nan
    with pytest.raises(crpfb.CrpfbError):
        det.process(bad)
    assert np.array_equal(det.filter_costs(0), costs)
    assert det.process(z).metric == r1.metric


def test_threshold_decision(lib):
    det = small_detector(lib)
    z = np.exp(2j * np.pi * 10 * np.arange(det.window_length) / 512)
    r = det.process(z)
    assert r.threshold == float("inf") and not r.detected
    det.set_threshold(r.metric * 0.5)
    r2 = det.process(z)
    assert r2.detected and r2.threshold == pytest.approx(r.metric * 0.5)
    det.set_threshold(r.metric * 2)
    assert not det.process(z).detected


def test_no_threshold_refuses_decisions(lib):
    """A Detector without a threshold and without a table entry does not
    report detected=False at threshold +inf: it says how to set one."""
    cfg = crpfb.Config.sim2(lib=lib, filters=40, subs_per_block=8)
    assert crpfb.table_threshold(cfg) is None
    det = crpfb.Detector(cfg)
    assert det.threshold is None
    z = np.exp(2j * np.pi * 10 * np.arange(det.window_length) / 512)
    for call in (det.process, det.process_raw, lambda w: det.process_many(w[None, :])):
        with pytest.raises(crpfb.NoThresholdError, match="set_threshold") as e:
            call(z)
        assert isinstance(e.value, crpfb.CrpfbError) and e.value.name == "CRPFB_E_NO_TABLE_ENTRY"
    psi = det.metric(z)  # metrics need no threshold
    assert det.features(z)[0] == psi
    det.set_threshold(float("inf"))  # never detect, said explicitly
    r = det.process(z)
    assert det.threshold == r.threshold == float("inf") and not r.detected and r.metric == psi
    with pytest.raises(crpfb.NoThresholdError, match="pfa=0.001"):
        crpfb.Detector(cfg, pfa=1e-3)  # a table threshold asked for and absent


@pytest.mark.parametrize("preset,shape,pfa", [("sim2", 1.0, 1e-3), ("sim2", 0.5, 1e-2),
                                              ("sim3", 1.0, 1e-3)])
def test_threshold_from_the_table(lib, preset, shape, pfa):
    cfg = getattr(crpfb.Config, preset)(lib=lib)
    want = crpfb.threshold_lookup(cfg, pfa, noise_shape=shape)
    if (shape, pfa) == (1.0, 1e-3):
        det = crpfb.Detector(cfg)  # crpfb-detect's default: pfa 1e-3, Gaussian noise
    else:
        det = crpfb.Detector(cfg, pfa=pfa, noise_shape=shape)
    assert det.threshold == pytest.approx(want, rel=1e-7)
    z = np.exp(2j * np.pi * 10 * np.arange(det.window_length) / 512)
    r = det.process(z)
    assert r.threshold == pytest.approx(want, rel=1e-7) and r.detected == (r.metric > r.threshold)
    assert crpfb.Detector(cfg, threshold=float("inf")).process(z).detected is False


def test_metric_is_energy_minus_min_cost(lib):
    det = small_detector(lib, filters=50)
    rng = np.random.default_rng(1)
    z = rng.standard_normal(det.window_length) + 1j * rng.standard_normal(det.window_length)
    r = det.process(z)
    energy = np.sum(np.abs(z.astype(lib.cdtype).astype(complex)) ** 2)
    assert r.metric == pytest.approx(energy - det.filter_costs(0).min(), rel=1e-5)
    assert r.metric == pytest.approx(np.sum(r.local), rel=1e-5)


def test_threads_do_not_change_results(lib):
    if lib.max_threads < 2:
        pytest.skip("library built without threads")
    det = crpfb.Detector(crpfb.Config.sim2(lib=lib, filters=700), threshold=np.inf)
    rng = np.random.default_rng(2)
    z = rng.standard_normal(det.window_length) + 1j * rng.standard_normal(det.window_length)
    det.set_threads(1)
    r1, c1 = det.process(z), det.filter_costs(0)
    det.set_threads(2)
    r2, c2 = det.process(z), det.filter_costs(0)
    assert np.array_equal(c1, c2) and r1.metric == r2.metric
    assert np.array_equal(r1.freq, r2.freq)


def test_interleaved_real_input(lib):
    det = small_detector(lib)
    rng = np.random.default_rng(3)
    z = (rng.standard_normal(det.window_length) + 1j * rng.standard_normal(det.window_length))
    z = z.astype(lib.cdtype)
    assert det.process(z.view(lib.dtype)).metric == det.process(z).metric
