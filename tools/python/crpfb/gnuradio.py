"""A GNU Radio 3.10 block around crpfb.Stream: complex samples in, the same
samples out, and every event (crpfb.Event: the detected windows of the
stream merged, as crpfb-detect writes them) as a message on the "events"
port and as a stream tag.

    from gnuradio import blocks, gr
    from crpfb.gnuradio import detector
    tb = gr.top_block()
    src = blocks.vector_source_c(samples, False)
    det = detector(preset="sim2", threshold=30.0, samp_rate=512.0)
    snk = blocks.vector_sink_c()
    dbg = blocks.message_debug()
    tb.connect(src, det, snk)
    tb.msg_connect(det, "events", dbg, "store")
    tb.run()

Parameters (crpfb-detect's options, the same names as archive.settings):
preset ("best-sim2", the default as in crpfb-detect; "best-sim1", "best-sim3",
"sim1", "sim2", "sim3", "beyond"), filters (0: the preset's),
threshold (None: the table's for pfa; "beyond" needs one), pfa, hop (0: a
quarter window), normalise ("floor", "energy", "none"), samp_rate (the
flowgraph's rate, Hz: the samples are read as taken at the preset's rate,
as crpfb-detect --rate does, and times and frequencies are mapped back to
samp_rate; 0: the preset's), center_freq (Hz added to the frequencies:
the tuner's centre, as a SigMF core:frequency).

A message is a PMT dict of the event line's fields: channel, start, end,
peak_start, windows (integers), time_start, time_end, freq_low, freq_high,
peak_metric (reals, seconds from the first sample and Hz), track_time and
track_freq (f64 vectors: the best window's track). An event closes when a
window starts after its end, so its message and tag come later than its
samples: the tag (key "crpfb_event", the same dict as value) sits on the
event's last sample (end - 1) when that sample is in the output of the work
call in which the event closed, else on that call's first sample (the
earliest GNU Radio can still tag). The events still open when the input
ends close in stop() and are sent as messages only (nothing is left to
tag); a message_debug has finished by then (GNU Radio tells a block of the
end of its input only after its message consumers), so they are kept in
the block's at_stop (and events: every event sent, in order).

Needs GNU Radio's Python packages (Debian: apt-get install gnuradio) and a
numpy they were built for (Debian's own; see docs/gnuradio.md).
"""

import sys
from typing import List, Optional

import numpy as np

try:
    import pmt
    from gnuradio import gr
    _MISSING = None
except Exception as e:   # noqa: BLE001 (ImportError, or a numpy GNU Radio was not built for)
    gr = pmt = None
    _MISSING = f"{type(e).__name__}: {e}"

TAG_KEY = "crpfb_event"
PORT = "events"


def event_pmt(e):
    """A crpfb.Event as the PMT dict the block sends."""
    d = pmt.make_dict()
    for k in ("channel", "start", "end", "peak_start", "windows"):
        d = pmt.dict_add(d, pmt.intern(k), pmt.from_uint64(int(getattr(e, k))))
    for k in ("time_start", "time_end", "freq_low", "freq_high", "peak_metric"):
        d = pmt.dict_add(d, pmt.intern(k), pmt.from_double(float(getattr(e, k))))
    d = pmt.dict_add(d, pmt.intern("track_time"),
                     pmt.init_f64vector(len(e.track), [float(t) for t in e.track[:, 0]]))
    d = pmt.dict_add(d, pmt.intern("track_freq"),
                     pmt.init_f64vector(len(e.track), [float(f) for f in e.track[:, 1]]))
    return d


def event_dict(msg) -> dict:
    """A message of the block back as a Python dict (the event line's fields,
    track as [[t, f], ...])."""
    d = pmt.to_python(msg)
    out = {k: d[k] for k in ("channel", "start", "end", "time_start", "time_end", "freq_low",
                             "freq_high", "peak_metric", "peak_start", "windows")}
    out["track"] = [[float(t), float(f)] for t, f in zip(d["track_time"], d["track_freq"])]
    return out


def _stream(preset, filters, threshold, pfa, hop, normalise, samp_rate, center_freq):
    """The crpfb.Stream of the block's parameters (archive.settings: the
    arithmetic and refusals of crpfb-detect's options)."""
    from .archive import settings
    from .binding import Config
    from .events import Frame
    from .stream import Stream

    spec = settings(preset, hop=hop or None, threshold=threshold, pfa=pfa,
                    normalise=normalise, filters=filters or None, quiet=True)
    cfg = Config.default(**spec["config"])
    frame = Frame(rate=samp_rate or None, frequency=center_freq)
    return Stream(cfg, hop=spec["hop"], normalise=normalise, threshold=spec["threshold"],
                  frame=frame)


if gr is not None:
    class detector(gr.sync_block):
        """crpfb's detector as a GNU Radio sync block (the module's notes):
        complex64 in and out unchanged, events on the "events" message port
        and as "crpfb_event" stream tags."""

        def __init__(self, preset: str = "best-sim2", threshold: Optional[float] = None,
                     pfa: float = 1e-3, hop: int = 0, samp_rate: float = 0.0,
                     center_freq: float = 0.0, filters: int = 0,
                     normalise: str = "floor") -> None:
            gr.sync_block.__init__(self, name="crpfb_detector", in_sig=[np.complex64],
                                   out_sig=[np.complex64])
            self.stream = _stream(preset, filters, threshold, pfa, hop, normalise, samp_rate,
                                  center_freq)
            self.message_port_register_out(pmt.intern(PORT))
            self.events: List = []    # every event sent, in order
            self.at_stop: List = []   # those closed by stop()
            self.error: Optional[BaseException] = None

        def work(self, input_items, output_items):
            """Pass the samples through; push them into the stream; send the
            events that closed."""
            z = input_items[0]
            output_items[0][:] = z
            try:
                self.stream.push(z)
            except Exception as e:   # noqa: BLE001 (an exception in work hangs the flowgraph)
                self.error = e
                sys.stderr.write(f"crpfb_detector: {e}; the block stops\n")
                return -1            # WORK_DONE
            self._send(self.stream.pop_events(), (self.nitems_written(0), len(z)))
            return len(z)

        def stop(self) -> bool:
            """The end of the input: the open events close and are sent (as
            messages; GNU Radio has no output left to tag)."""
            self.stream.flush()
            self.at_stop = self.stream.pop_events()
            self._send(self.at_stop, None)
            return True

        def _send(self, events, output):
            for e in events:
                d = event_pmt(e)
                if output is not None:
                    first, n = output
                    last = e.end - 1
                    at = last if first <= last < first + n else first
                    self.add_item_tag(0, at, pmt.intern(TAG_KEY), d)
                self.message_port_pub(pmt.intern(PORT), d)
                self.events.append(e)
else:
    def detector(*args, **kwargs):
        """Stands in for the block when GNU Radio cannot be imported: says why."""
        raise ImportError(f"crpfb.gnuradio needs GNU Radio 3.10's Python packages "
                          f"(Debian: apt-get install gnuradio), and the numpy they were "
                          f"built for: {_MISSING}")
