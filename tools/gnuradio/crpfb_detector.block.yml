# crpfb's detector in GNU Radio Companion (GNU Radio 3.10): the block of
# tools/python/crpfb/gnuradio.py. GRC finds it with
#   GRC_BLOCKS_PATH=/path/to/crpfb/tools/gnuradio gnuradio-companion
# (crpfb importable: pip install ./tools/python, or PYTHONPATH=tools/python).
id: crpfb_detector
label: crpfb detector
category: '[crpfb]'
flags: [python]

parameters:
- id: preset
  label: Preset
  dtype: enum
  default: "'best-sim2'"
  options: ["'best-sim2'", "'best-sim1'", "'best-sim3'", "'sim1'", "'sim2'", "'sim3'", "'beyond'"]
  option_labels: [best-sim2, best-sim1, best-sim3, sim1, sim2, sim3, beyond]
- id: threshold
  label: Threshold (0 = the table's at Pfa)
  dtype: real
  default: '0'
- id: pfa
  label: Pfa
  dtype: real
  default: '1e-3'
- id: hop
  label: Hop (0 = a quarter window)
  dtype: int
  default: '0'
- id: samp_rate
  label: Sample rate (0 = the preset's)
  dtype: real
  default: samp_rate
- id: center_freq
  label: Centre frequency
  dtype: real
  default: '0'
- id: filters
  label: Filters (0 = the preset's)
  dtype: int
  default: '0'
- id: normalise
  label: Normalise
  dtype: enum
  default: "'floor'"
  options: ["'floor'", "'energy'", "'none'"]
  option_labels: [floor, energy, none]

inputs:
- domain: stream
  dtype: complex

outputs:
- domain: stream
  dtype: complex
- domain: message
  id: events
  optional: true

templates:
  imports: from crpfb.gnuradio import detector as crpfb_detector
  make: |-
    crpfb_detector(preset=${preset}, threshold=(${threshold} or None), pfa=${pfa}, hop=${hop},
        samp_rate=${samp_rate}, center_freq=${center_freq}, filters=${filters},
        normalise=${normalise})

documentation: |-
  crpfb's track-before-detect detector on a complex stream (crpfb.Stream).
  The samples pass through unchanged. Every event (the detected windows
  merged: start and end, lowest and highest frequency, peak metric, the best
  window's track) goes out as a PMT dict on the "events" message port and as
  a "crpfb_event" stream tag. The samples are read as taken at the preset's
  rate (crpfb-detect --rate); times and frequencies are given at Sample rate,
  plus Centre frequency. docs/gnuradio.md.

file_format: 1
