"""EMG -> MEP (corticomap.emg) on synthetic recordings written with MNE (FIF) and MNE's exporters
(EDF through edfio, BrainVision through pybv): MEPs of known peak-to-peak amplitude and latency,
mains hum, drift, white noise, a stimulus artefact and pre-activated pulses.

The MEP is one period of a sine, 8 ms long, starting 20 ms after the pulse: its first peak (the
minimum) lies at 22 ms, exactly on a sample at 5 kHz, and its peak-to-peak amplitude is A.
SNR = MEP power over its 8 ms / total noise power (white + hum + drift)."""

import json
import subprocess

import numpy as np
import pytest

from corticomap import emg

FS = 5000.0
ONSET_MS, PERIOD_MS = 20.0, 8.0
LATENCY_MS = ONSET_MS + PERIOD_MS / 4  # 22 ms


def mep(t_ms, amp):
    """MEP of peak-to-peak `amp` starting ONSET_MS after the pulse (t_ms relative to the pulse)."""
    u = (t_ms - ONSET_MS) / PERIOD_MS
    return np.where((u >= 0) & (u <= 1), -0.5 * amp * np.sin(2 * np.pi * u), 0.0)


def synthetic(seed=4, n=24, white=2.0, hum=18.0, drift=3.0, preact=(3, 10, 17), artefact=3000.0):
    """Continuous 2-channel EMG in uV: pulses every 2.5 s from 1 s, MEP amplitudes 400-2000 uV."""
    rng = np.random.default_rng(seed)
    dur = 1.0 + n * 2.5 + 1.0
    t = np.arange(int(dur * FS)) / FS
    onsets = 1.0 + 2.5 * np.arange(n) + rng.uniform(-0.2, 0.2, n)
    onsets = np.round(onsets * FS) / FS  # on samples
    amps = rng.uniform(400, 2000, size=(n, 2))
    x = np.zeros((2, len(t)))
    for k in range(2):
        x[k] = (
            white * rng.standard_normal(len(t))
            + hum * np.sin(2 * np.pi * 50 * t + k)
            + drift * np.sin(2 * np.pi * 0.2 * t)
        )
    from scipy import signal

    sos = signal.butter(4, [20, 450], btype="bandpass", fs=FS, output="sos")
    for i, s in enumerate(onsets):
        tm = (t - s) * 1000
        for k in range(2):
            sel = (tm > -40) & (tm < 60)
            x[k, sel] += mep(tm[sel], amps[i, k])
            spike = (tm >= 0) & (tm < 0.4)
            x[k, spike] += artefact
        if i in preact:  # voluntary activity in the 300 ms before the pulse
            sel = (tm >= -300) & (tm < 0)
            burst = signal.sosfilt(sos, rng.standard_normal(sel.sum()))
            x[0, sel] += 60 * burst / burst.std()
    signal_power = (0.5 * amps.min()) ** 2 / 2
    noise_power = white**2 + hum**2 / 2 + drift**2 / 2
    return x, onsets, amps, 10 * np.log10(signal_power / noise_power)


def raw_from(x, onsets):
    import mne

    info = mne.create_info(["APB", "FDI"], FS, ch_types="emg")
    raw = mne.io.RawArray(x * 1e-6, info, verbose="ERROR")
    raw.set_annotations(mne.Annotations(onsets, np.zeros(len(onsets)), ["TMS"] * len(onsets)))
    return raw


def check(meps, amps, preact):
    keep = ~meps.rejected
    rel = np.abs(meps.amplitude_uV - amps) / amps
    assert set(np.flatnonzero(meps.rejected)) == set(preact), meps.reason
    assert rel[keep].max() < 0.01, rel[keep].max()
    assert np.abs(meps.latency_ms[keep] - LATENCY_MS).max() <= 1000 / FS + 1e-9
    assert all("pre-activated" in meps.reason[i] for i in preact)
    return rel[keep].max()


@pytest.fixture(scope="module")
def recording(tmp_path_factory):
    x, onsets, amps, snr = synthetic()
    assert snr >= 20
    d = tmp_path_factory.mktemp("emg")
    raw = raw_from(x, onsets)
    fif = d / "session_raw.fif"
    raw.save(str(fif), verbose="ERROR")
    return d, raw, fif, onsets, amps


def test_fif_amplitudes_latencies_and_preactivation(recording):
    _, _, fif, onsets, amps = recording
    rec, meps = emg.process(str(fif), notch_hz=50)
    np.testing.assert_allclose(meps.trigger_times_ms, onsets * 1000, atol=1e-6)
    err = check(meps, amps, (3, 10, 17))
    print(f"FIF: largest amplitude error {100 * err:.3f} %")
    # without the notch the 8 uV hum stays in the band: still within 1 % at this SNR? report only
    _, m2 = emg.process(str(fif))
    kept = ~m2.rejected
    worst = 100 * np.max(np.abs(m2.amplitude_uV - amps)[kept] / amps[kept])
    print(f"FIF without notch: largest amplitude error {worst:.3f} %")


@pytest.mark.parametrize("fmt,suffix", [("edf", ".edf"), ("brainvision", ".vhdr")])
def test_exported_formats(recording, fmt, suffix):
    import mne

    d, raw, _, onsets, amps = recording
    out = d / f"session{suffix}"
    try:
        mne.export.export_raw(str(out), raw, fmt=fmt, overwrite=True, verbose="ERROR")
    except (ImportError, ModuleNotFoundError) as e:  # edfio / pybv missing
        pytest.skip(f"MNE cannot export {fmt}: {e}")
    rec, meps = emg.process(str(out), notch_hz=50, trigger="TMS")
    np.testing.assert_allclose(meps.trigger_times_ms, onsets * 1000, atol=1000 / FS)
    err = check(meps, amps, (3, 10, 17))
    print(f"{fmt}: largest amplitude error {100 * err:.3f} %")


def test_plain_epochs_npy_and_csv(tmp_path):
    # epochs of 250 ms are too short for the 0.5 Hz wide notch: this recording has no hum
    x, onsets, amps, _ = synthetic(seed=9, n=6, preact=(2,), hum=0.0)
    a, b = int(-0.15 * FS), int(0.1 * FS)
    starts = np.round(onsets * FS).astype(int)
    ep = np.stack([x[:, s + a : s + b + 1] for s in starts])
    np.save(tmp_path / "ep.npy", ep)
    _, meps = emg.process(str(tmp_path / "ep.npy"), sfreq=FS, epoch_start_ms=1000 * a / FS, channels=["APB", "FDI"])
    check(meps, amps, (2,))
    np.savetxt(tmp_path / "ep.csv", ep[:, 0, :], delimiter=",")
    _, m1 = emg.process(str(tmp_path / "ep.csv"), sfreq=FS, epoch_start_ms=1000 * a / FS)
    np.testing.assert_allclose(m1.amplitude_uV[:, 0], meps.amplitude_uV[:, 0], rtol=1e-12)
    with pytest.raises(ValueError, match="--sfreq"):
        emg.process(str(tmp_path / "ep.npy"))


def test_running_median_thesis_5_4_and_site_means():
    y = np.array([1.0, 5.0, 2.0, 8.0, 3.0, 3.0])
    # middle value of each (x_{i-1}, x_i, x_{i+1}); the ends keep theirs
    np.testing.assert_array_equal(emg.running_median(y), [1, 2, 5, 3, 3, 3])
    order = np.array([5, 4, 3, 2, 1, 0])  # reversed order: same neighbours
    np.testing.assert_array_equal(emg.running_median(y, order=order), [1, 2, 5, 3, 3, 3])
    np.testing.assert_array_equal(emg.running_median(y, 5), [1, 5, 3, 3, 3, 3])
    with pytest.raises(ValueError):
        emg.running_median(y, 2)
    labels, means, counts = emg.average_by_site(
        [1, 2, 3, 10, 20], ["a", "a", "a", "b", "b"], rejected=[False, False, True, False, False]
    )
    assert labels == ["a", "b"] and counts.tolist() == [2, 2]
    np.testing.assert_array_equal(means, [1.5, 15])
    assert emg.sites_by_distance([[0, 0, 0], [1, 0, 0], [10, 0, 0], [0.5, 0.5, 0]], 2.0) == [0, 0, 1, 0]


def test_pairing_errors_name_both_files():
    emg.pair_with_navigator([0, 1000, 2000], [500, 1500, 2510], "nav.xml", "emg.vhdr")
    with pytest.raises(ValueError, match=r"nav.xml has 3 pulses but emg.vhdr has 2 triggers"):
        emg.pair_with_navigator([0, 1000, 2000], [0, 1000], "nav.xml", "emg.vhdr")
    with pytest.raises(ValueError, match=r"pulse 3: nav.xml .* emg.vhdr"):
        emg.pair_with_navigator([0, 1000, 2000], [0, 1000, 2500], "nav.xml", "emg.vhdr")


def test_recording_without_triggers_is_an_error(tmp_path):
    import mne

    info = mne.create_info(["APB"], FS, ch_types="emg")
    raw = mne.io.RawArray(np.zeros((1, 5000)), info, verbose="ERROR")
    f = tmp_path / "none_raw.fif"
    raw.save(str(f), verbose="ERROR")
    with pytest.raises(ValueError, match=r"none_raw.fif: no triggers"):
        emg.process(str(f))


def test_emg_cli(recording, tmp_path):
    from cli_support import corticomap_cli

    _, _, fif, _, amps = recording
    exe = corticomap_cli("emg")
    out = tmp_path / "meps.csv"
    p = subprocess.run([exe, "emg", str(fif), "--notch-hz", "50", "--out", str(out)], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    s = json.loads(p.stdout)
    assert s["emg"]["n_rejected"] == 3 and s["emg"]["channels"] == ["APB", "FDI"]
    header = out.read_text().splitlines()[0].split(",")
    assert header[:4] == ["pulse", "time_ms", "rejected", "reason"] and "APB_latency_ms" in header
    table = np.genfromtxt(out, delimiter=",", names=True, dtype=None, encoding="utf-8")
    np.testing.assert_allclose(table["APB_uV"][table["rejected"] == 0], amps[table["rejected"] == 0, 0], rtol=0.01)
    # bad input: exit 2, one message, nothing written
    bad = tmp_path / "bad.csv"
    p = subprocess.run([exe, "emg", str(tmp_path / "missing.vhdr"), "--out", str(bad)], capture_output=True, text=True)
    assert p.returncode == 2 and "missing.vhdr" in p.stderr and not bad.exists()
    p = subprocess.run([exe, "emg", str(fif), "--window-ms", "35", "--out", str(bad)], capture_output=True, text=True)
    assert p.returncode == 2 and "--window-ms" in p.stderr and not bad.exists()
