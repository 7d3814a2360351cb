"""The one integer rule (crpfb._checks.as_int) at every public entry point.

The package's public callables are walked (their signatures); every
parameter that takes an integer -- by annotation, or by a name of INT_NAMES
-- must have a case here telling its C range and how to call it, and each
case is called with 2**32 + 1, 2**64 + 1, -1 and 1.5 wherever they fall
outside that range (1.5 always does): a TypeError or ValueError naming the
parameter must come back, never a value cut to 32 or 64 bits."""

import inspect
import re
import typing

import numpy as np
import pytest

import crpfb
from crpfb import (_checks, _lib, archive, binding, calibration, events, gev, hull, noise, plot,
                   recordings, stream, thresholds)

MODULES = (binding, _lib, stream, thresholds, gev, noise, hull, recordings, archive, calibration,
           plot, events)

INT_NAMES = {"channels", "hop", "threads", "floor_hold", "seed", "window", "n", "n_out",
             "block", "filt", "i", "m", "k", "stream", "w", "w0", "w1", "windows",
             "calibrate_windows", "channel", "filters", "peel", "peeled", "range_bytes",
             "workers", "samples", "start", "stop"}

BAD = (2**32 + 1, 2**64 + 1, -1, 1.5)
U32, U64, SIZE, UINT = _checks.U32, _checks.U64, _checks.SIZE, _checks.UINT
COUNT = (0, 2**63 - 1)  # a Python count (archive): any non-negative int


def _is_int_annotation(a):
    if a is int:
        return True
    return int in typing.get_args(a) and all(t in (int, type(None)) for t in typing.get_args(a))


def public_integer_parameters():
    """{"module.callable": [parameter, ...]} over MODULES."""
    out = {}

    def visit(qual, fn):
        try:
            sig = inspect.signature(fn)
        except (TypeError, ValueError):
            return
        names = [p.name for p in sig.parameters.values()
                 if p.name in INT_NAMES or _is_int_annotation(p.annotation)]
        if names:
            out[qual] = names

    for mod in MODULES:
        short = mod.__name__.split(".")[-1]
        for name, obj in vars(mod).items():
            if name.startswith("_") or getattr(obj, "__module__", None) != mod.__name__:
                continue
            if inspect.isclass(obj):
                visit(f"{short}.{name}", obj)
                for attr, member in vars(obj).items():
                    if attr.startswith("_"):
                        continue
                    if isinstance(member, (classmethod, staticmethod)):
                        member = member.__func__
                    if inspect.isfunction(member):
                        visit(f"{short}.{name}.{attr}", member)
            elif inspect.isfunction(obj):
                visit(f"{short}.{name}", obj)
    return out


class Ctx:
    """What the cases call with: a library, a small configuration, a Detector
    that has run one window, a noise window, a raw recording."""

    def __init__(self, lib, tmp):
        self.lib = lib
        self.cfg = crpfb.Config.sim2(lib=lib, filters=64)
        self.det = crpfb.Detector(self.cfg, threshold=np.inf)
        self.z = noise.gaussian(1, 0, self.det.window_length, lib=lib)
        self.det.process(self.z)
        self.path = tmp / "r.cf32"
        self.path.write_bytes(np.zeros(2048, np.complex64).tobytes())
        self.rec = recordings.open_recording(self.path)


# (callable, parameter): (lo, hi, call(ctx, value))
CASES = {
    ("binding.Detector", "threads"): (*UINT, lambda c, v: crpfb.Detector(c.cfg, threads=v)),
    ("binding.Detector.set_threads", "threads"): (*UINT, lambda c, v: c.det.set_threads(v)),
    ("binding.Detector.filter_costs", "block"): (*U32, lambda c, v: c.det.filter_costs(v)),
    ("binding.Detector.filter_trajectory", "block"):
        (*U32, lambda c, v: c.det.filter_trajectory(v, 0)),
    ("binding.Detector.filter_trajectory", "filt"):
        (*U32, lambda c, v: c.det.filter_trajectory(0, v)),
    ("binding.Detector.if_curve_raw", "n_out"): (*SIZE, lambda c, v: c.det.if_curve_raw(v)),
    ("_lib.Library.rng_draw", "seed"): (*U64, lambda c, v: c.lib.rng_draw(v, 0, 0, 0, 0, 0)),
    ("_lib.Library.rng_draw", "i"): (*U32, lambda c, v: c.lib.rng_draw(1, v, 0, 0, 0, 0)),
    ("_lib.Library.rng_draw", "m"): (*U32, lambda c, v: c.lib.rng_draw(1, 0, v, 0, 0, 0)),
    ("_lib.Library.rng_draw", "k"): (*U32, lambda c, v: c.lib.rng_draw(1, 0, 0, v, 0, 0)),
    ("_lib.Library.rng_draw", "block"): (*U32, lambda c, v: c.lib.rng_draw(1, 0, 0, 0, v, 0)),
    ("_lib.Library.rng_draw", "stream"): (*U32, lambda c, v: c.lib.rng_draw(1, 0, 0, 0, 0, v)),
    ("_lib.Library.status_name", "status"): (*_checks.INT, lambda c, v: c.lib.status_name(v)),
    ("_lib.Library.check", "status"): (*_checks.INT, lambda c, v: c.lib.check(v)),
    ("_lib.Library.uniform", "w"): (*U32, lambda c, v: c.lib.uniform(v)),
    ("_lib.Library.normal", "w0"): (*U32, lambda c, v: c.lib.normal(v, 1)),
    ("_lib.Library.normal", "w1"): (*U32, lambda c, v: c.lib.normal(1, v)),
    ("stream.Stream", "channels"): (*U32, lambda c, v: crpfb.Stream(c.cfg, channels=v)),
    ("stream.Stream", "hop"): (*SIZE, lambda c, v: crpfb.Stream(c.cfg, hop=v)),
    ("stream.Stream", "threads"): (*UINT, lambda c, v: crpfb.Stream(c.cfg, threads=v)),
    ("stream.Stream", "floor_hold"): (*U32, lambda c, v: crpfb.Stream(c.cfg, floor_hold=v)),
    ("stream.stream", "hop"): (*SIZE, lambda c, v: list(c.det.stream([c.z], hop=v))),
    ("stream.stream", "threads"): (*UINT, lambda c, v: list(c.det.stream([c.z], threads=v))),
    ("stream.stream", "channels"): (*U32, lambda c, v: list(c.det.stream([c.z], channels=v))),
    ("stream.stream_events", "hop"):
        (*SIZE, lambda c, v: list(crpfb.stream_events(c.det, [c.z], hop=v))),
    ("stream.stream_events", "threads"):
        (*UINT, lambda c, v: list(crpfb.stream_events(c.det, [c.z], threads=v))),
    ("stream.stream_events", "channels"):
        (*U32, lambda c, v: list(crpfb.stream_events(c.det, [c.z], channels=v))),
    ("events.Events", "channels"): (1, 2**32 - 1, lambda c, v: crpfb.Events(c.cfg, channels=v)),
    ("events.Frame.centre", "n"): (*U64, lambda c, v: events.Frame(frequency=1.0).centre(v)),
    ("recordings.Recording.frequency", "n"): (*U64, lambda c, v: c.rec.frequency(v)),
    ("stream.chunk_array", "channels"): (*U32, lambda c, v: stream.chunk_array(c.z, v)),
    ("noise.cgg", "seed"): (*U64, lambda c, v: noise.cgg(v, 0, 0.5, 8, lib=c.lib)),
    ("noise.cgg", "window"): (*U64, lambda c, v: noise.cgg(1, v, 0.5, 8, lib=c.lib)),
    ("noise.cgg", "n"): (*SIZE, lambda c, v: noise.cgg(1, 0, 0.5, v, lib=c.lib)),
    ("noise.cgg_mix", "seed"): (*U64, lambda c, v: noise.cgg_mix(v, 0, 8, lib=c.lib)),
    ("noise.cgg_mix", "window"): (*U64, lambda c, v: noise.cgg_mix(1, v, 8, lib=c.lib)),
    ("noise.cgg_mix", "n"): (*SIZE, lambda c, v: noise.cgg_mix(1, 0, v, lib=c.lib)),
    ("noise.gaussian", "seed"): (*U64, lambda c, v: noise.gaussian(v, 0, 8, lib=c.lib)),
    ("noise.gaussian", "window"): (*U64, lambda c, v: noise.gaussian(1, v, 8, lib=c.lib)),
    ("noise.gaussian", "n"): (*SIZE, lambda c, v: noise.gaussian(1, 0, v, lib=c.lib)),
    ("noise.model", "seed"): (*U64, lambda c, v: noise.model(v, 0, 0.5, 8)),
    ("noise.model", "window"): (*U64, lambda c, v: noise.model(1, v, 0.5, 8)),
    ("noise.model", "n"): (*SIZE, lambda c, v: noise.model(1, 0, 0.5, v)),
    ("hull.Hull", "peeled"): (*SIZE, lambda c, v: hull.Hull([0.0, 1, 0], [0.0, 0, 1], v, lib=c.lib)),
    ("hull.hull_peel_count", "n"): (*SIZE, lambda c, v: hull.hull_peel_count(v, 0.1, lib=c.lib)),
    ("hull.hull_learn", "peel"):
        (*SIZE, lambda c, v: hull.hull_learn(np.arange(20.0), np.arange(20.0) ** 2, peel=v,
                                              lib=c.lib)),
    ("recordings.Recording.read", "start"): (*COUNT, lambda c, v: c.rec.read(v, 2048)),
    ("recordings.Recording.read", "stop"): (*COUNT, lambda c, v: c.rec.read(0, v)),
    ("recordings.mix_down", "start"):
        (*COUNT, lambda c, v: recordings.mix_down(c.z.astype(np.complex64), v, 0.25)),
    ("archive.window_starts", "samples"): (*COUNT, lambda c, v: archive.window_starts(v, 512, 128)),
    ("archive.window_starts", "window"): (*COUNT, lambda c, v: archive.window_starts(4096, v, 128)),
    ("archive.window_starts", "hop"): (*COUNT, lambda c, v: archive.window_starts(4096, 512, v)),
    ("archive.plan_file", "window"): (*COUNT, lambda c, v: archive.plan_file(c.rec, v, 128)),
    ("archive.plan_file", "hop"): (*COUNT, lambda c, v: archive.plan_file(c.rec, 512, v)),
    ("archive.plan", "window"): (*COUNT, lambda c, v: archive.plan([c.rec], v, 128)),
    ("archive.plan", "hop"): (*COUNT, lambda c, v: archive.plan([c.rec], 512, v)),
    ("archive.plan", "range_bytes"):
        (*COUNT, lambda c, v: archive.plan([c.rec], 512, 128, range_bytes=v)),
    ("archive.calibrate", "windows"): (*COUNT, lambda c, v: archive.calibrate(c.cfg, v)),
    ("calibration.calibrate", "windows"):
        (1, 2**32 - 1, lambda c, v: calibration.calibrate(c.cfg, v, 1e-3)),
    ("plot.plot", "channel"): (0, 0, lambda c, v: plot.plot(c.path, channel=v, rate=1000.0)),
    ("plot.plot", "nfft"): (8, 1 << 20, lambda c, v: plot.plot(c.path, nfft=v, rate=1000.0)),
    ("plot.plot", "dpi"): (1, 10000, lambda c, v: plot.plot(c.path, dpi=v, rate=1000.0)),
    ("plot.spectrogram", "nfft"): (8, 1 << 20, lambda c, v: plot.spectrogram(c.z, 1.0, nfft=v)),
    ("plot.spectrogram", "hop"): (1, 1 << 40, lambda c, v: plot.spectrogram(c.z, 1.0, hop=v)),
    ("archive.settings", "hop"): (*SIZE, lambda c, v: archive.settings(filters=64, hop=v)),
    ("archive.settings", "calibrate_windows"):
        (*COUNT, lambda c, v: archive.settings(filters=64, calibrate_windows=v)),
    ("archive.settings", "channel"): (*U32, lambda c, v: archive.settings(filters=64, channel=v)),
    ("archive.settings", "threads"): (*UINT, lambda c, v: archive.settings(filters=64, threads=v)),
    ("archive.settings", "filters"): (*U32, lambda c, v: archive.settings(filters=v)),
}

# integer parameters of the Config (keywords of every Config constructor, update, replace)
CONFIG_INTS = [k for k in crpfb.CONFIG_FIELDS if binding._CONFIG_KINDS[k] != _lib.F64]
for _k in CONFIG_INTS:
    _lo, _hi = _lib.KIND_RANGE[binding._CONFIG_KINDS[_k]]
    CASES[("binding.Config", _k)] = (_lo, _hi, lambda c, v, k=_k: crpfb.Config(lib=c.lib, **{k: v}))
    CASES[("binding.Config.sim2", _k)] = (_lo, _hi,
                                          lambda c, v, k=_k: crpfb.Config.sim2(lib=c.lib, **{k: v}))
    CASES[("binding.Config.update", _k)] = (_lo, _hi, lambda c, v, k=_k: c.cfg.replace().update(**{k: v}))
    CASES[("binding.Detector", _k)] = (_lo, _hi, lambda c, v, k=_k: crpfb.Detector(c.cfg, **{k: v}))

# parameters that reach C only through a cluster run: their checks are those of
# the cases above (settings, plan), not called here
NOT_CALLED = {("archive.detect", "range_bytes"), ("archive.detect", "workers"),
              ("archive.detect_to_parquet", "range_bytes"),
              ("archive.detect_to_parquet", "workers")}
# records the package builds itself (an exception's fields, planned tasks, an opened
# recording), not entry points
NOT_CALLED |= {("_lib.CrpfbError", "status"), ("archive.Task", "first"), ("archive.Task", "stop"),
               ("recordings.Recording", "channels"), ("recordings.Recording", "data_offset"),
               ("recordings.Recording", "frame_bytes"), ("recordings.Recording", "samples"),
               ("plot.Event", "channel"), ("plot.Event", "start"), ("plot.Event", "end"),
               ("plot.Event", "peak_start"), ("plot.Event", "windows"),
               ("plot.Score", "detected"), ("plot.Score", "missed"), ("plot.Score", "false")}
# a name of INT_NAMES that is a time in seconds here (a real, checked by as_real)
NOT_CALLED |= {("plot.plot", "start")}

def test_every_integer_parameter_has_a_case():
    found = {(q, p) for q, ps in public_integer_parameters().items() for p in ps}
    missing = found - set(CASES) - NOT_CALLED
    assert not missing, f"integer parameters without a case: {sorted(missing)}"
    stale = {k for k in set(CASES) | NOT_CALLED
             if k not in found and not k[0].startswith("binding.Config")
             and k[0] != "binding.Detector"}
    assert not stale, f"cases of no parameter: {sorted(stale)}"


def _bad_cases():
    for (qual, param), (lo, hi, call) in sorted(CASES.items(), key=lambda kv: kv[0]):
        for v in BAD:
            if isinstance(v, int) and lo <= v <= hi:
                continue
            yield pytest.param(qual, param, v, call, id=f"{qual}-{param}-{v}")


@pytest.fixture(scope="module")
def ctx(lib, tmp_path_factory):
    return Ctx(lib, tmp_path_factory.mktemp("ints"))


@pytest.mark.parametrize("qual,param,value,call", list(_bad_cases()))
def test_bad_integer_refused(ctx, qual, param, value, call):
    want = TypeError if not isinstance(value, int) else (TypeError, ValueError)
    with pytest.raises(want) as e:
        call(ctx, value)
    assert re.search(rf"\b{param}\b", str(e.value)), f"the error does not name {param}: {e.value}"


# the cut-offs once seen, by name
@pytest.mark.parametrize("kw,error", [
    (dict(channels=2**32 + 1), ValueError), (dict(hop=2**64 + 1), ValueError),
    (dict(threads=2**32 + 1), ValueError), (dict(floor_hold=2**32 + 16), ValueError),
    (dict(floor_hold=-1), ValueError), (dict(hop=1.5), TypeError), (dict(channels=2.7), TypeError),
    (dict(channels=True), TypeError), (dict(hop=np.float64(2.0)), TypeError)])
def test_stream_cut_offs(ctx, kw, error):
    with pytest.raises(error, match=next(iter(kw))):
        crpfb.Stream(ctx.cfg, **kw)


def test_detector_stream_hop_cut_off(ctx):
    with pytest.raises(ValueError, match="hop"):
        ctx.det.stream([ctx.z], hop=2**64 + 128)
    with pytest.raises(TypeError, match="hop"):
        ctx.det.stream([ctx.z], hop=1.5)


def test_in_range_integers_still_reach_c(ctx):
    """The C type's values are C's to judge: hop beyond the window is its
    CRPFB_E_ARGUMENT, not a Python refusal; numpy integers are integers."""
    with pytest.raises(crpfb.CrpfbError) as e:
        crpfb.Stream(ctx.cfg, hop=2**32 + 1)
    assert e.value.name == "CRPFB_E_ARGUMENT"
    s = crpfb.Stream(ctx.cfg, hop=np.uint16(128), channels=np.int64(2))
    assert (s.hop, s.channels) == (128, 2)
    a = noise.cgg(np.uint64(2**64 - 1), 2**64 - 1, 0.5, 4, lib=ctx.lib)
    np.testing.assert_allclose(a, noise.model(2**64 - 1, 2**64 - 1, 0.5, 4), rtol=1e-5)
