"""EMG -> motor evoked potentials (thesis §4.5.1.3): read, filter, measure, check, average.

The rules (defaults in DEFAULTS, the same for the Python API and `corticomap emg`):

- Reading: continuous recordings through MNE (BrainVision .vhdr, EDF/BDF, FIF) with the pulses
  as annotations (EDF+, BrainVision markers, FIF annotations; `trigger` picks a description when
  there are several) or as events on a stim channel (FIF); or plain epochs (.npy of shape
  (n_pulses, n_channels, n_samples) or (n_pulses, n_samples), .csv with one epoch per row, one
  channel) with `sfreq` and `epoch_start_ms` (time of the first sample relative to the pulse).
  MNE gives volts; everything here is in microvolts (uV) and milliseconds.
- Stimulus artefact: samples in `artifact_ms` (default -1 ... 5 ms) are replaced by a straight line
  between their neighbours before filtering, so the zero-phase filter does not smear the artefact
  into the background window.
- Filter: zero-phase Butterworth band-pass `band_hz` (thesis: 1.6 Hz - 1 kHz; order 2 applied
  forwards and backwards, scipy.signal.sosfiltfilt; the upper edge is left out when it is not
  below the Nyquist frequency), optional notch (`notch_hz`, e.g. 50, quality factor NOTCH_Q = 100, also
  zero-phase). Continuous data are filtered before epoching.
- MEP: peak-to-peak amplitude = max - min of the filtered EMG in `window_ms` after the pulse
  (default 18-35 ms, pyNIBS' window for hand muscles; the thesis took negative to positive peak);
  latency_ms = time of the earlier of the two peaks.
- Background: RMS of the filtered EMG in `background_ms` (default -105 ... -5 ms). A pulse whose
  background exceeds `background_max_uV` (default 20 uV) in any channel is pre-activated: rejected,
  with the reason. Rejected pulses keep their numbers but are left out of averages and maps.
- Per-site averaging (thesis: 3-10 stimuli per site): mean over the non-rejected pulses of a site.
- Running median (thesis §5.4): each value replaced by the median of itself and its neighbours
  (size 3 by default) in a given order; the ends keep their values.
- Pairing with navigator pulses: by time (intervals from the first pulse must agree within
  `pair_tolerance_ms`, default 20 ms); different counts or times are an error naming both files.
"""

from __future__ import annotations

import os
import re
from dataclasses import dataclass, field

import numpy as np

DEFAULTS = {
    "window_ms": (18.0, 35.0),
    "background_ms": (-105.0, -5.0),
    "background_max_uV": 20.0,
    "band_hz": (1.6, 1000.0),
    "notch_hz": None,
    "artifact_ms": (-1.0, 5.0),
    "pair_tolerance_ms": 20.0,
    "running_median": 0,
}


# Notch quality factor: bandwidth f/Q = 0.5 Hz at 50 Hz. A notch also removes the MEP's own
# component at that frequency; at Q = 30 the synthetic 8 ms MEP of test_emg.py lost 0.9 % of its
# peak-to-peak amplitude, at Q = 100 0.3 % (docs/formats.md).
NOTCH_Q = 100.0


class EmgError(ValueError):
    """Bad EMG input: the message names the file and what was expected."""


@dataclass
class Recording:
    """EMG around each pulse: data (n_pulses, n_channels, n_samples) in uV, filtered."""

    path: str
    sfreq: float
    channels: list
    epochs: np.ndarray
    epoch_start_ms: float
    trigger_times_ms: np.ndarray  # pulse times in the recording (ms from its start; NaN for plain epochs)
    notes: list = field(default_factory=list)

    def times_ms(self):
        return self.epoch_start_ms + np.arange(self.epochs.shape[2]) * 1000.0 / self.sfreq


@dataclass
class MepTable:
    """Per pulse and channel: amplitude_uV, latency_ms, background_uV; per pulse rejected + reason."""

    channels: list
    amplitude_uV: np.ndarray
    latency_ms: np.ndarray
    background_uV: np.ndarray
    rejected: np.ndarray
    reason: list
    trigger_times_ms: np.ndarray

    def to_dict(self):
        return {
            "channels": list(self.channels),
            "n_pulses": int(len(self.rejected)),
            "n_rejected": int(self.rejected.sum()),
            "amplitude_uV": self.amplitude_uV.tolist(),
            "latency_ms": self.latency_ms.tolist(),
            "background_uV": self.background_uV.tolist(),
            "rejected": self.rejected.tolist(),
            "reason": list(self.reason),
        }

    def write_csv(self, path, extra=None):
        """One row per pulse: pulse, time_ms, rejected, reason, then per channel <ch>_uV,
        <ch>_latency_ms, <ch>_background_uV (plus `extra` columns {name: values}). Atomic."""
        cols = ["pulse", "time_ms", "rejected", "reason"]
        for c in self.channels:
            cols += [f"{c}_uV", f"{c}_latency_ms", f"{c}_background_uV"]
        extra = extra or {}
        cols += list(extra)
        lines = [",".join(cols)]
        for i in range(len(self.rejected)):
            row = [
                str(i + 1),
                _num(self.trigger_times_ms[i]),
                "1" if self.rejected[i] else "0",
                _csv_text(self.reason[i]),
            ]
            for k in range(len(self.channels)):
                row += [_num(self.amplitude_uV[i, k]), _num(self.latency_ms[i, k]), _num(self.background_uV[i, k])]
            row += [_csv_text(str(v[i])) if isinstance(v[i], str) else _num(v[i]) for v in extra.values()]
            lines.append(",".join(row))
        write_text_atomically(path, "\n".join(lines) + "\n")


def _num(v):
    return "nan" if v is None or not np.isfinite(v) else repr(float(v))


def _csv_text(s):
    return '"' + s.replace('"', '""') + '"' if ("," in s or '"' in s) else s


def write_text_atomically(path, text):
    """Writes via a temporary name in the same folder and renames (no partial file on failure)."""
    tmp = f"{path}.tmp-{os.getpid()}"
    try:
        with open(tmp, "w", encoding="utf-8") as f:
            f.write(text)
        os.replace(tmp, path)
    except OSError as e:
        if os.path.exists(tmp):
            os.remove(tmp)
        raise EmgError(f"{path}: cannot write ({e.strerror})") from None


# ---- reading ----------------------------------------------------------------------------------


def _check_window(name, w):
    w = tuple(float(x) for x in w)
    if len(w) != 2 or not (w[0] < w[1]) or not all(np.isfinite(w)):
        raise EmgError(f"{name}: expected two increasing numbers, got {w}")
    return w


def read_emg(
    path,
    channels=None,
    trigger=None,
    sfreq=None,
    epoch_start_ms=None,
    band_hz=DEFAULTS["band_hz"],
    notch_hz=DEFAULTS["notch_hz"],
    artifact_ms=DEFAULTS["artifact_ms"],
    epoch_ms=(-150.0, 100.0),
):
    """Reads EMG with its pulses and returns filtered epochs (Recording). See the module doc."""
    path = str(path)
    if not os.path.exists(path):
        raise EmgError(f"{path}: no such file")
    lower = path.lower()
    if lower.endswith(".npy") or lower.endswith(".csv"):
        return _read_epochs(path, sfreq, epoch_start_ms, band_hz, notch_hz, artifact_ms, channels)
    return _read_continuous(path, channels, trigger, band_hz, notch_hz, artifact_ms, epoch_ms)


def _read_epochs(path, sfreq, epoch_start_ms, band_hz, notch_hz, artifact_ms, channels):
    if sfreq is None or epoch_start_ms is None:
        raise EmgError(
            f"{path}: plain epochs need the sampling rate (--sfreq) and the time of the first sample "
            "relative to the pulse (--epoch-start-ms)"
        )
    if not (float(sfreq) > 0):
        raise EmgError(f"{path}: --sfreq must be positive")
    try:
        if path.lower().endswith(".npy"):
            x = np.load(path, allow_pickle=False)
        else:
            x = np.loadtxt(path, delimiter=",", comments="#", ndmin=2)
    except (ValueError, OSError) as e:
        raise EmgError(f"{path}: cannot read epochs ({e})") from None
    x = np.asarray(x, dtype=float)
    if x.ndim == 2:
        x = x[:, None, :]
    if x.ndim != 3 or x.shape[0] < 1 or x.shape[2] < 2:
        raise EmgError(
            f"{path}: expected epochs of shape (n_pulses, n_samples) or (n_pulses, n_channels, n_samples), "
            f"got {x.shape}"
        )
    if not np.all(np.isfinite(x)):
        bad = np.argwhere(~np.isfinite(x))[0]
        raise EmgError(f"{path}: epoch {bad[0] + 1} has a non-finite sample")
    names = list(channels) if channels else [f"EMG{k + 1}" for k in range(x.shape[1])]
    if len(names) != x.shape[1]:
        raise EmgError(f"{path}: {len(names)} channel names for {x.shape[1]} channels")
    rec = Recording(path, float(sfreq), names, x.copy(), float(epoch_start_ms), np.full(x.shape[0], np.nan))
    t = rec.times_ms()
    if notch_hz and x.shape[2] / float(sfreq) < NOTCH_Q / (np.pi * float(notch_hz)):
        rec.notes.append(
            f"epochs of {1000 * x.shape[2] / float(sfreq):.0f} ms are shorter than the notch's ringing "
            f"({1000 * NOTCH_Q / (np.pi * float(notch_hz)):.0f} ms): hum is not removed well; notch the "
            "continuous recording instead"
        )
    for i in range(x.shape[0]):
        for k in range(x.shape[1]):
            rec.epochs[i, k] = _filter(
                _blank(rec.epochs[i, k], t, artifact_ms), rec.sfreq, band_hz, notch_hz, rec.notes
            )
    return rec


def _read_continuous(path, channels, trigger, band_hz, notch_hz, artifact_ms, epoch_ms):
    import mne

    mne.set_log_level("ERROR")
    try:
        raw = mne.io.read_raw(path, preload=True, verbose="ERROR")
    except Exception as e:  # MNE raises many types for unreadable files
        raise EmgError(
            f"{path}: cannot read the recording with MNE ({type(e).__name__}: {e}); expected BrainVision "
            ".vhdr, EDF/BDF or FIF"
        ) from None
    sfreq = float(raw.info["sfreq"])
    onsets = _trigger_samples(raw, path, trigger)
    stim = set(mne.pick_types(raw.info, stim=True, meg=False, eeg=False, emg=False, misc=False).tolist())
    names = [raw.ch_names[i] for i in range(len(raw.ch_names)) if i not in stim]
    if channels:
        missing = [c for c in channels if c not in raw.ch_names]
        if missing:
            raise EmgError(f"{path}: no channel {', '.join(missing)}; channels: {', '.join(names)}")
        names = list(channels)
    if not names:
        raise EmgError(f"{path}: no EMG channel")
    data = raw.get_data(picks=names) * 1e6  # V -> uV
    t_all = np.arange(data.shape[1]) * 1000.0 / sfreq
    notes = []
    for k in range(data.shape[0]):
        x = data[k]
        for s in onsets:
            x = _blank(x, t_all - s * 1000.0 / sfreq, artifact_ms)
        data[k] = _filter(x, sfreq, band_hz, notch_hz, notes)
    a = int(np.floor(epoch_ms[0] * sfreq / 1000.0))
    b = int(np.ceil(epoch_ms[1] * sfreq / 1000.0))
    epochs = np.empty((len(onsets), len(names), b - a + 1))
    for i, s in enumerate(onsets):
        if s + a < 0 or s + b >= data.shape[1]:
            raise EmgError(
                f"{path}: pulse {i + 1} at {s / sfreq:.3f} s is closer than {-epoch_ms[0]:.0f} ms / "
                f"{epoch_ms[1]:.0f} ms to the start or end of the recording"
            )
        epochs[i] = data[:, s + a : s + b + 1]
    return Recording(path, sfreq, names, epochs, a * 1000.0 / sfreq, onsets * 1000.0 / sfreq, notes)


def _trigger_samples(raw, path, trigger):
    import mne

    ann = [a for a in raw.annotations if not re.match(r"(?i)^(bad|edge|new segment)", a["description"])]
    if ann:
        descs = sorted({a["description"] for a in ann})
        if trigger is not None:
            # BrainVision markers read as "<type>/<description>" (e.g. Comment/TMS, Stimulus/S  1)
            chosen = [a for a in ann if a["description"] == trigger or a["description"].endswith("/" + trigger)]
            if not chosen:
                raise EmgError(f"{path}: no annotation '{trigger}'; annotations present: {', '.join(descs)}")
        elif len(descs) > 1:
            raise EmgError(
                f"{path}: annotations of several kinds ({', '.join(descs)}): choose the pulses with --trigger"
            )
        else:
            chosen = ann
        onsets = np.array([int(round((a["onset"] - raw.first_time) * raw.info["sfreq"])) for a in chosen])
        return np.sort(onsets)
    stim = mne.pick_types(raw.info, stim=True, meg=False, eeg=False, emg=False)
    if len(stim):
        name = trigger if trigger in raw.ch_names else raw.ch_names[stim[0]]
        ev = mne.find_events(raw, stim_channel=name, shortest_event=1, verbose="ERROR")
        if len(ev):
            return ev[:, 0] - raw.first_samp
    raise EmgError(f"{path}: no triggers: the recording has no annotations (markers) and no events on a stim channel")


def _blank(x, t_ms, artifact_ms):
    """x with the samples in artifact_ms replaced by a line between the samples around them."""
    if artifact_ms is None:
        return x
    inside = (t_ms >= artifact_ms[0]) & (t_ms <= artifact_ms[1])
    if not inside.any():
        return x
    idx = np.flatnonzero(inside)
    lo, hi = idx[0] - 1, idx[-1] + 1
    if lo < 0 or hi >= len(x):
        return x
    y = np.array(x, dtype=float)
    y[idx] = np.interp(idx, [lo, hi], [x[lo], x[hi]])
    return y


def _filter(x, sfreq, band_hz, notch_hz, notes):
    from scipy import signal

    nyq = sfreq / 2
    y = np.asarray(x, dtype=float)
    if band_hz is not None:
        lo, hi = float(band_hz[0]), float(band_hz[1])
        if hi >= nyq:
            if "upper" not in " ".join(notes):
                notes.append(f"upper band edge {hi:g} Hz is not below the Nyquist frequency {nyq:g} Hz: high-pass only")
            sos = signal.butter(2, lo, btype="highpass", fs=sfreq, output="sos")
        else:
            sos = signal.butter(2, [lo, hi], btype="bandpass", fs=sfreq, output="sos")
        y = signal.sosfiltfilt(sos, y)
    if notch_hz:
        b, a = signal.iirnotch(float(notch_hz), NOTCH_Q, fs=sfreq)
        y = signal.filtfilt(b, a, y)
    return y


# ---- measuring --------------------------------------------------------------------------------


def compute_meps(
    rec,
    window_ms=DEFAULTS["window_ms"],
    background_ms=DEFAULTS["background_ms"],
    background_max_uV=DEFAULTS["background_max_uV"],
):
    """Peak-to-peak amplitude, latency and background RMS per pulse and channel (MepTable)."""
    window_ms = _check_window("window_ms", window_ms)
    background_ms = _check_window("background_ms", background_ms)
    t = rec.times_ms()
    w = (t >= window_ms[0]) & (t <= window_ms[1])
    bg = (t >= background_ms[0]) & (t <= background_ms[1])
    if w.sum() < 2:
        raise EmgError(
            f"{rec.path}: the MEP window {window_ms} ms lies outside the epochs ({t[0]:.1f} ... {t[-1]:.1f} ms)"
        )
    if bg.sum() < 2:
        raise EmgError(
            f"{rec.path}: the background window {background_ms} ms lies outside the epochs "
            f"({t[0]:.1f} ... {t[-1]:.1f} ms)"
        )
    x = rec.epochs[:, :, w]
    tw = t[w]
    imax, imin = x.argmax(axis=2), x.argmin(axis=2)
    amp = x.max(axis=2) - x.min(axis=2)
    lat = tw[np.minimum(imax, imin)]
    back = np.sqrt((rec.epochs[:, :, bg] ** 2).mean(axis=2))
    rejected = (back > background_max_uV).any(axis=1)
    reason = []
    for i in range(len(rejected)):
        if rejected[i]:
            k = int(np.argmax(back[i]))
            reason.append(
                f"pre-activated: background RMS {back[i, k]:.1f} uV in {rec.channels[k]} > {background_max_uV:g} uV"
            )
        else:
            reason.append("")
    return MepTable(list(rec.channels), amp, lat, back, rejected, reason, rec.trigger_times_ms.copy())


def running_median(values, size=3, order=None):
    """Thesis §5.4: each value -> median of itself and its (size - 1) / 2 neighbours on each side,
    neighbours taken in `order` (indices, e.g. np.argsort of the position along a line; default
    the given order). The first and last (size - 1) / 2 values keep theirs. 1-D or (n, m)."""
    v = np.asarray(values, dtype=float)
    size = int(size)
    if size < 1 or size % 2 == 0:
        raise EmgError(f"running median: size must be an odd number >= 1, got {size}")
    if size == 1 or len(v) < size:
        return v.copy()
    idx = np.arange(len(v)) if order is None else np.asarray(order)
    if sorted(idx.tolist()) != list(range(len(v))):
        raise EmgError("running median: order must be a permutation of the pulses")
    s = v[idx]
    out = s.copy()
    h = size // 2
    for i in range(h, len(s) - h):
        out[i] = np.median(s[i - h : i + h + 1], axis=0)
    res = np.empty_like(v)
    res[idx] = out
    return res


def average_by_site(values, sites, rejected=None):
    """Mean of values (n,) or (n, m) per site label over the non-rejected pulses. Returns
    (labels in first-appearance order, means (n_sites[, m]), counts)."""
    v = np.asarray(values, dtype=float)
    sites = list(sites)
    if len(sites) != len(v):
        raise EmgError(f"average_by_site: {len(sites)} site labels for {len(v)} pulses")
    keep = np.ones(len(v), bool) if rejected is None else ~np.asarray(rejected, bool)
    labels = list(dict.fromkeys(sites))
    means, counts = [], []
    for lab in labels:
        sel = np.array([s == lab for s in sites]) & keep
        counts.append(int(sel.sum()))
        means.append(v[sel].mean(axis=0) if sel.any() else np.full(v.shape[1:], np.nan))
    return labels, np.array(means), np.array(counts)


def sites_by_distance(positions, radius_mm):
    """Site labels: a pulse joins the first site whose first pulse lies within radius_mm (greedy,
    in pulse order); labels 0, 1, ..."""
    p = np.asarray(positions, dtype=float)
    if not (radius_mm > 0):
        raise EmgError("site radius must be positive (mm)")
    firsts, labels = [], []
    for x in p:
        for k, f in enumerate(firsts):
            if np.linalg.norm(x - f) <= radius_mm:
                labels.append(k)
                break
        else:
            firsts.append(x)
            labels.append(len(firsts) - 1)
    return labels


def pair_with_navigator(
    nav_times_ms,
    emg_times_ms,
    nav_path="navigator file",
    emg_path="EMG file",
    tolerance_ms=DEFAULTS["pair_tolerance_ms"],
):
    """Checks that the EMG triggers are the navigator's pulses, one to one in order: equal counts,
    and (where both have times) intervals from the first pulse equal within tolerance_ms.
    Returns a note (str) or raises EmgError naming both files, the pulse and the times."""
    nav = np.asarray(nav_times_ms, dtype=float)
    emg = np.asarray(emg_times_ms, dtype=float)
    if len(nav) != len(emg):
        raise EmgError(
            f"{nav_path} has {len(nav)} pulses but {emg_path} has {len(emg)} triggers: they must be the same "
            "pulses (remove extra triggers or markers, or export the whole session)"
        )
    if len(nav) == 0:
        raise EmgError(f"{emg_path}: no triggers")
    if not (np.isfinite(nav).all() and np.isfinite(emg).all()):
        return "paired by order (no pulse times to compare)"
    d = (nav - nav[0]) - (emg - emg[0])
    bad = np.flatnonzero(np.abs(d) > tolerance_ms)
    if len(bad):
        i = int(bad[0])
        raise EmgError(
            f"pulse {i + 1}: {nav_path} has it {nav[i] - nav[0]:.1f} ms after the first pulse, {emg_path} "
            f"{emg[i] - emg[0]:.1f} ms (more than {tolerance_ms:g} ms apart): the pulses do not match"
        )
    return f"paired by time (largest interval difference {np.abs(d).max():.2f} ms)"


def process(path, **options):
    """read_emg + compute_meps with one set of options (the `corticomap emg` workflow)."""
    read_keys = {"channels", "trigger", "sfreq", "epoch_start_ms", "band_hz", "notch_hz", "artifact_ms"}
    mep_keys = {"window_ms", "background_ms", "background_max_uV"}
    unknown = set(options) - read_keys - mep_keys
    if unknown:
        raise TypeError(f"unknown options: {', '.join(sorted(unknown))}")
    rec = read_emg(path, **{k: v for k, v in options.items() if k in read_keys})
    return rec, compute_meps(rec, **{k: v for k, v in options.items() if k in mep_keys})


__all__ = [
    "DEFAULTS",
    "EmgError",
    "Recording",
    "MepTable",
    "read_emg",
    "compute_meps",
    "running_median",
    "average_by_site",
    "sites_by_distance",
    "pair_with_navigator",
    "process",
    "write_text_atomically",
]
