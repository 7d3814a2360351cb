"""The struct mirrors of the binding against the library's field table
(crpfb_fields.h): every mirrored struct, every field's offset, size and kind,
and the checker itself on tables with a field swapped, resized or missing."""

import ctypes

import pytest

import crpfb
from crpfb import _lib, binding


def test_every_table_struct_is_mirrored_and_matches(any_lib):
    table = any_lib.field_table()
    # an independent reading of the table: its structs and their fields, in order
    structs = {}
    for t, name, off, size, kind in table:
        structs.setdefault(t, []).append((name, off, size, kind))
    for cname, spec in _lib.MIRRORS.items():
        mine = _lib.mirror_layout(any_lib.structs[cname], spec)
        assert mine == structs[cname], cname
        assert ctypes.sizeof(any_lib.structs[cname]) == any_lib.dll.crpfb_struct_size(cname.encode())
    # every struct of the table is mirrored (crpfb_calibration too)
    assert set(structs) == set(_lib.MIRRORS)


def test_table_names_the_nested_config(lib):
    names = [r[1] for r in lib.field_table() if r[0] == "crpfb_config"]
    assert "followup.candidates" in names and "crpf.resampler" in names and "fb.tv_kind" in names
    assert len(names) == len(crpfb.CONFIG_FIELDS)
    assert [binding.CONFIG_C_NAMES[f] for f in crpfb.CONFIG_FIELDS] == names


@pytest.mark.parametrize("flat,nested", [
    ("resampler", "crpf.resampler"), ("backward", "fb.backward"), ("tv_kind", "fb.tv_kind"),
    ("groups", "crpf.groups"), ("imh_steps", "crpf.imh_steps"),
    ("rna_exchange", "crpf.rna_exchange"), ("front_end_shape", "front_end.shape"),
    ("grid_df", "grid.df"), ("followup_candidates", "followup.candidates"),
    ("chain_jump_f", "chain.jump_f"), ("followup_whole", "followup.whole")])
def test_flat_names_reach_the_nested_fields(lib, flat, nested):
    cfg = crpfb.Config.sim2(lib=lib)
    value = 0.25 if "." in nested and nested.split(".")[1] in ("shape", "df", "rna_exchange") else 3
    setattr(cfg, flat, value)
    # read the bytes at the table's offset, as C would
    row = next(r for r in lib.field_table() if r[0] == "crpfb_config" and r[1] == nested)
    ctype = {_lib.F64: ctypes.c_double, _lib.U32: ctypes.c_uint32, _lib.I32: ctypes.c_int32}[row[4]]
    raw = ctype.from_buffer_copy(bytes(cfg.struct)[row[2]:row[2] + row[3]]).value
    assert raw == value and getattr(cfg, flat) == value
    assert cfg.as_dict()[flat] == value


def _table(lib):
    return lib.field_table()


def _check(lib, cname, table, size=None):
    struct = lib.structs[cname]
    _lib.check_layout(cname, _lib.mirror_layout(struct, _lib.MIRRORS[cname]),
                      ctypes.sizeof(struct), table,
                      ctypes.sizeof(struct) if size is None else size)


def test_checker_accepts_the_library(lib):
    for cname in _lib.MIRRORS:
        _check(lib, cname, _table(lib))


def test_checker_two_fields_swapped(lib):
    t = _table(lib)
    i = next(k for k, r in enumerate(t) if r[:2] == ("crpfb_config", "followup.candidates"))
    j = next(k for k, r in enumerate(t) if r[:2] == ("crpfb_config", "followup.spans"))
    (a, b) = t[i], t[j]
    t[i], t[j] = (a[0], a[1], b[2], a[3], a[4]), (b[0], b[1], a[2], b[3], b[4])
    with pytest.raises(crpfb.CrpfbAbiError) as e:
        _check(lib, "crpfb_config", t)
    msg = str(e.value)
    assert "crpfb_config.followup.candidates: offset" in msg
    assert "crpfb_config.followup.spans: offset" in msg


def test_checker_resized_field(lib):
    t = _table(lib)
    i = next(k for k, r in enumerate(t) if r[:2] == ("crpfb_stream_config", "hop"))
    r = t[i]
    t[i] = (r[0], r[1], r[2], 4, _lib.U32)
    with pytest.raises(crpfb.CrpfbAbiError) as e:
        _check(lib, "crpfb_stream_config", t)
    assert "crpfb_stream_config.hop: size 4 in the library, 8 in the binding" in str(e.value)
    assert "crpfb_stream_config.hop: kind uint32_t in the library, size_t in the binding" \
        in str(e.value)


def test_checker_missing_and_extra_field(lib):
    t = [r for r in _table(lib) if r[:2] != ("crpfb_window_result", "psi")]
    with pytest.raises(crpfb.CrpfbAbiError, match=r"crpfb_window_result\.psi: missing"):
        _check(lib, "crpfb_window_result", t)
    t = _table(lib) + [("crpfb_result", "extra", 88, 8, _lib.F64)]
    with pytest.raises(crpfb.CrpfbAbiError, match=r"crpfb_result\.extra: in the library, not"):
        _check(lib, "crpfb_result", t)


def test_checker_kind_and_total_size(lib):
    t = _table(lib)
    i = next(k for k, r in enumerate(t) if r[:2] == ("crpfb_config", "seed"))
    r = t[i]
    t[i] = r[:4] + (_lib.F64,)
    with pytest.raises(crpfb.CrpfbAbiError, match=r"crpfb_config\.seed: kind double"):
        _check(lib, "crpfb_config", t)
    with pytest.raises(crpfb.CrpfbAbiError, match=r"crpfb_result: size 1 in the library"):
        _check(lib, "crpfb_result", _table(lib), size=1)
    with pytest.raises(crpfb.CrpfbAbiError, match="crpfb_result: not in the library"):
        _check(lib, "crpfb_result", [r for r in _table(lib) if r[0] != "crpfb_result"])


def test_load_refuses_a_mirror_that_differs(lib, monkeypatch):
    """The check runs on load: a stream config mirror with two fields swapped."""
    spec = list(_lib.STREAM_CONFIG_SPEC)
    spec[4], spec[5] = spec[5], spec[4]  # floor_alpha <-> floor_clip: same size, same kind
    monkeypatch.setitem(_lib.MIRRORS, "crpfb_stream_config", tuple(spec))
    monkeypatch.setattr(_lib, "StreamConfigStruct",
                        _lib.make_struct("crpfb_stream_config", tuple(spec), {}))
    with pytest.raises(crpfb.CrpfbAbiError, match=r"crpfb_stream_config\.floor_alpha: offset"):
        _lib.Library(lib.path)


def test_status_names_match_the_library(lib):
    """The fallback names (a library too old to name a status) are the library's own."""
    from crpfb._lib import STATUS_NAMES
    for v in range(-200, 1):
        got = lib.dll.crpfb_status_str(v).decode()
        assert STATUS_NAMES.get(v, "CRPFB_E_UNKNOWN") == got, (v, got)
