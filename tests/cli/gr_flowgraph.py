"""The flowgraph of test_gnuradio.py, run by an interpreter that imports GNU
Radio: vector_source_c -> crpfb.gnuradio.detector -> vector_sink_c, the
block's "events" port to a message_debug; tb.run(). Prints one JSON object:
the messages, the tags, the events the block sent (stop() included) and
whether the samples came through unchanged.

    python3 gr_flowgraph.py SAMPLES.cf32 '{"preset": "sim2", ...}'
    python3 gr_flowgraph.py --grc YAML_DIR

--grc: GNU Radio Companion's own loader reads the block's YAML, a flowgraph
(vector source -> crpfb detector -> null sink, events -> message debug, a
samp_rate variable) is validated, and the block's rendered make line is run:
prints whether the flowgraph is valid, its errors, the make line and the
type it built.
"""

import json
import sys

import numpy as np
import pmt
from gnuradio import blocks, gr

from crpfb.gnuradio import TAG_KEY, detector, event_dict


def grc(yaml_dir):
    from gnuradio.grc.core.platform import Platform

    p = Platform(version=gr.version(), prefs=gr.prefs(),
                 version_parts=(gr.major_version(), gr.api_version(), gr.minor_version()))
    p.build_library(path=[f"{gr.prefix()}/share/gnuradio/grc/blocks", yaml_dir])
    fg = p.make_flow_graph()
    fg.options_block.params["id"].set_value("top")
    var = fg.new_block("variable")
    var.params["id"].set_value("samp_rate")
    var.params["value"].set_value("512")
    blk, src = fg.new_block("crpfb_detector"), fg.new_block("blocks_vector_source_x")
    snk, dbg = fg.new_block("blocks_null_sink"), fg.new_block("blocks_message_debug")
    for name, b in (("det", blk), ("src", src), ("snk", snk), ("dbg", dbg)):
        b.params["id"].set_value(name)
    blk.params["threshold"].set_value("30")
    blk.params["filters"].set_value("64")
    fg.connect(src.sources[0], blk.sinks[0])
    fg.connect(blk.sources[0], snk.sinks[0])
    fg.connect(blk.sources[1], dbg.sinks[0])
    fg.rewrite()
    fg.validate()
    imports, make = blk.templates.render("imports"), blk.templates.render("make")
    scope = {"samp_rate": 512.0}
    exec(imports, scope)
    built = eval(make, scope)
    print(json.dumps({"valid": fg.is_valid(), "errors": [str(e) for e in fg.iter_error_messages()],
                      "make": make, "built": type(built).__name__,
                      "threshold": built.stream.sc.threshold, "rate": built.stream._events._rate,
                      "filters": built.stream.cfg.filters}))


def main():
    if sys.argv[1] == "--grc":
        return grc(sys.argv[2])
    z = np.fromfile(sys.argv[1], dtype=np.complex64)
    params = json.loads(sys.argv[2])
    tb = gr.top_block()
    src = blocks.vector_source_c(z.tolist(), False)
    det = detector(**params)
    snk = blocks.vector_sink_c()
    dbg = blocks.message_debug()
    tb.connect(src, det, snk)
    tb.msg_connect(det, "events", dbg, "store")
    tb.run()
    tags = [dict(offset=t.offset, value=event_dict(t.value)) for t in snk.tags()
            if pmt.symbol_to_string(t.key) == TAG_KEY]
    print(json.dumps({
        "messages": [event_dict(dbg.get_message(i)) for i in range(dbg.num_messages())],
        "tags": tags,
        "events": [e.as_dict() for e in det.events],
        "at_stop": len(det.at_stop),
        "unchanged": bool(np.array_equal(np.asarray(snk.data(), np.complex64), z)),
        "gnuradio": gr.version(),
    }))


if __name__ == "__main__":
    main()
