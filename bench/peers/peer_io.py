"""Shared file reading and trace printing for the Python peers.

The files are described in peer_files.h: train.csv (x0,x1,x2,y) and
init.csv (seed,p0..p25 in gyrocomp's flat 3x5x1 layout: W1 5x3 column-major,
b1, W2 1x5, b2). Every peer prints "trainer,seed,epoch,cpu_s,mse" lines.
"""

import csv
import os
import time

import numpy as np


def read_train(directory):
    data = np.loadtxt(os.path.join(directory, "train.csv"), delimiter=",", skiprows=1)
    return data[:, :3], data[:, 3]


def read_inits(directory):
    """[(seed, W1 (5x3), b1 (5), W2 (1x5), b2 (1))] per initial network."""
    inits = []
    with open(os.path.join(directory, "init.csv")) as f:
        rows = csv.reader(f)
        next(rows)
        for row in rows:
            p = np.array([float(v) for v in row[1:]])
            w1 = p[0:15].reshape(3, 5).T  # column-major 5x3
            inits.append((int(row[0]), w1, p[15:20], p[20:25].reshape(1, 5), p[25:26]))
    return inits


def forward(x, init):
    """The 3x5x1 net of an init.csv row on the rows of x."""
    _, w1, b1, w2, b2 = init
    return (np.tanh(x @ w1.T + b1) @ w2.T + b2).ravel()


def cpu_seconds():
    return time.process_time()


def print_trace(trainer, seed, trace):
    """trace: [(epoch, cpu_s, mse)]."""
    for epoch, cpu_s, mse in trace:
        print(f"{trainer},{seed},{epoch},{cpu_s:.6f},{mse:.17g}")


def print_header():
    print("trainer,seed,epoch,cpu_s,mse")
