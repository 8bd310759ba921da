#!/usr/bin/python3
"""PyTorch side of the race (run.sh): the paper's estimator trained on the same
data with the same batch size and optimiser settings as gaitdds, plus batch
and single-sample inference of both networks. Prints one JSON line.

Usage: race.py DIR EPOCHS THREADS   (DIR written by `train_race write`)
"""
import ctypes
import json
import statistics
import sys
import time

import numpy as np
import torch


def openblas_core():
    """The kernel OpenBLAS picked (the point of unsetting OPENBLAS_CORETYPE)."""
    for line in open("/proc/self/maps"):
        if "libopenblas" in line:
            lib = ctypes.CDLL(line.split()[-1])
            lib.openblas_get_corename.restype = ctypes.c_char_p
            return lib.openblas_get_corename().decode()
    return "not loaded"


def glorot(net):
    """gaitdds's initialisation: Glorot-uniform weights, zero biases."""
    for layer in net:
        if isinstance(layer, torch.nn.Linear):
            torch.nn.init.xavier_uniform_(layer.weight)
            torch.nn.init.zeros_(layer.bias)
    return net


def read_set(data_dir, prefix):
    inputs = np.fromfile(f"{data_dir}/{prefix}inputs.f32", dtype=np.float32).reshape(-1, 360)
    targets = np.fromfile(f"{data_dir}/{prefix}targets.f32", dtype=np.float32).reshape(-1, 3)
    return torch.from_numpy(inputs), torch.from_numpy(targets)


def estimator():
    return torch.nn.Sequential(
        torch.nn.Linear(360, 128), torch.nn.ReLU(),
        torch.nn.Linear(128, 128), torch.nn.ReLU(),
        torch.nn.Linear(128, 128), torch.nn.ReLU(),
        torch.nn.Linear(128, 3))


def classifier():
    return torch.nn.Sequential(
        torch.nn.Linear(360, 128), torch.nn.Tanh(),
        torch.nn.Linear(128, 128), torch.nn.Tanh(),
        torch.nn.Linear(128, 3), torch.nn.Softmax(dim=1))


def main():
    data_dir, epochs, threads = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    torch.set_num_threads(threads)
    torch.manual_seed(1)
    inputs, targets = read_set(data_dir, "")
    validation_inputs, validation_targets = read_set(data_dir, "validation_")
    n = inputs.shape[0]

    net = glorot(estimator())
    optimiser = torch.optim.Adam(net.parameters(), lr=1e-3, betas=(0.9, 0.999), eps=1e-7)
    loss_fn = torch.nn.MSELoss()
    epoch_s, train_loss, validation_loss = [], [], []
    for _ in range(epochs):
        start = time.perf_counter()
        net.train()
        order = torch.randperm(n)
        batch_losses = []
        for first in range(0, n, 2048):
            index = order[first:first + 2048]
            optimiser.zero_grad()
            loss = loss_fn(net(inputs[index]), targets[index])
            loss.backward()
            optimiser.step()
            batch_losses.append(float(loss))
        # gaitdds's epoch: the mean of its batch losses, then the loss over the
        # whole validation set, both inside the epoch's time.
        net.eval()
        with torch.no_grad():
            validation_loss.append(float(loss_fn(net(validation_inputs), validation_targets)))
        train_loss.append(statistics.fmean(batch_losses))
        epoch_s.append(time.perf_counter() - start)

    net.eval()
    cls = glorot(classifier()).eval()
    batch_samples = min(n, 65536)
    rates = []
    with torch.no_grad():
        for _ in range(5):
            start = time.perf_counter()
            for first in range(0, batch_samples, 8192):
                block = inputs[first:first + 8192]
                net(block)
                cls(block)
            rates.append(batch_samples / (time.perf_counter() - start))
        single_us = []
        for i in range(2000):
            window = inputs[i % 64].unsqueeze(0)  # hot, as in a service
            start = time.perf_counter()
            net(window)
            cls(window)
            single_us.append((time.perf_counter() - start) * 1e6)

    print(json.dumps({"framework": "pytorch " + torch.__version__, "samples": n, "threads": threads,
                      "epoch_s": round(statistics.median(epoch_s), 4),
                      "batch_samples_per_s": round(statistics.median(rates)),
                      "single_sample_us": round(statistics.median(single_us), 3),
                      "epoch_seconds": [round(v, 4) for v in epoch_s],
                      "epoch_mean_train_loss": [round(v, 5) for v in train_loss],
                      "validation_loss": [round(v, 5) for v in validation_loss],
                      "openblas_core": openblas_core()}))


if __name__ == "__main__":
    main()
