#!/usr/bin/python3
"""Writes the golden vectors that tests/unit/test_filters.cpp and
test_preprocessor.cpp compare gaitdds against, computed independently with
scipy.signal (Debian package python3-scipy).

Run once from this folder and commit the output; rerun only if the method's
constants change:   /usr/bin/python3 generate_golden_vectors.py
"""
import numpy as np
from scipy import signal

FS_HZ = 200.0
CUTOFF_HZ = 12.0
TIME_CONSTANT_ANGLE_S = 1.0
TIME_CONSTANT_VELOCITY_S = 1.0 / 3.0
RESPONSE_SAMPLES = 400
PIPELINE_SAMPLES = 2000


def pseudo_integrator(time_constant_s):
    return signal.bilinear([1.0], [time_constant_s, 1.0], fs=FS_HZ)


FILTERS = {
    "butterworth": signal.butter(2, CUTOFF_HZ, btype="low", fs=FS_HZ),
    "pseudo_angle": pseudo_integrator(TIME_CONSTANT_ANGLE_S),
    "pseudo_velocity": pseudo_integrator(TIME_CONSTANT_VELOCITY_S),
}


def write_csv(path, header, columns):
    with open(path, "w") as out:
        out.write(",".join(header) + "\n")
        for row in zip(*columns):
            out.write(",".join(f"{v:.17g}" for v in row) + "\n")


def write_coefficients():
    with open("filter_coefficients.csv", "w") as out:
        out.write("filter,b0,b1,b2,a0,a1,a2\n")
        for name, (b, a) in FILTERS.items():
            b = np.pad(b, (0, 3 - len(b)))
            a = np.pad(a, (0, 3 - len(a)))
            out.write(name + "," + ",".join(f"{v:.17g}" for v in (*b, *a)) + "\n")


def write_responses():
    impulse = np.zeros(RESPONSE_SAMPLES)
    impulse[0] = 1.0
    step = np.ones(RESPONSE_SAMPLES)
    header, columns = ["n"], [np.arange(RESPONSE_SAMPLES)]
    for name, (b, a) in FILTERS.items():
        header += [name + "_impulse", name + "_step"]
        columns += [signal.lfilter(b, a, impulse), signal.lfilter(b, a, step)]
    write_csv("filter_responses.csv", header, columns)


def steady_state_filter(b, a, x):
    """Causal filtering that starts in the steady state of the first sample."""
    return signal.lfilter(b, a, x, zi=signal.lfilter_zi(b, a) * x[0])[0]


def write_pipeline():
    """Six features of a deterministic gait-like signal, as the paper defines them."""
    t = np.arange(PIPELINE_SAMPLES) / FS_HZ
    rng = np.random.RandomState(20261213)
    stride_hz = 1.0 / 1.1
    acc_long = 9.81 + 3.0 * np.sin(2 * np.pi * stride_hz * t) + 1.5 * np.sin(2 * np.pi * 2 * stride_hz * t + 0.4)
    acc_ap = 0.5 + 2.0 * np.cos(2 * np.pi * stride_hz * t + 1.0)
    gyro_ml = 0.3 + 3.5 * np.sin(2 * np.pi * stride_hz * t - 0.7) + 0.8 * np.sin(2 * np.pi * 3 * stride_hz * t)
    acc_long += rng.normal(0.0, 0.5, PIPELINE_SAMPLES)
    acc_ap += rng.normal(0.0, 0.5, PIPELINE_SAMPLES)
    gyro_ml += rng.normal(0.0, 0.1, PIPELINE_SAMPLES)

    lp_b, lp_a = FILTERS["butterworth"]
    lowpassed = [steady_state_filter(lp_b, lp_a, x) for x in (acc_long, acc_ap, gyro_ml)]
    vel_b, vel_a = FILTERS["pseudo_velocity"]
    ang_b, ang_a = FILTERS["pseudo_angle"]
    pseudo = [
        steady_state_filter(vel_b, vel_a, lowpassed[0]),
        steady_state_filter(vel_b, vel_a, lowpassed[1]),
        steady_state_filter(ang_b, ang_a, lowpassed[2]),
    ]
    header = ["acc_long_mps2", "acc_ap_mps2", "gyro_ml_radps",
              "acc_long_lp", "acc_ap_lp", "gyro_ml_lp", "vel_long_pseudo", "vel_ap_pseudo", "angle_ml_pseudo"]
    write_csv("pipeline_features.csv", header, [acc_long, acc_ap, gyro_ml, *lowpassed, *pseudo])


if __name__ == "__main__":
    write_coefficients()
    write_responses()
    write_pipeline()
