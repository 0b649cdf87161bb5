#!/usr/bin/python3
"""Writes tests/data/encoders/tiny_linear.pt, the TorchScript fixture of tests/encoders.

A (batch x 3 x 8 x 8) -> (batch x 4) linear map whose weights follow a closed formula, so the C++
test recomputes the expected output by hand without reading the module. Run with Debian's
python3-torch (1.13), from the repository root:

    /usr/bin/python3 tools/make_encoder_fixture.py
"""
import pathlib

import torch

IN_FEATURES = 3 * 8 * 8
OUT_FEATURES = 4


def weight(o: int, k: int) -> float:
    # the same formula is in tests/encoders/torchscript_test.cc
    return ((o * 7 + k * 3) % 11 - 5) / 20.0


def bias(o: int) -> float:
    return 0.1 * (o + 1) - 0.25


class TinyLinear(torch.nn.Module):
    def __init__(self):
        super().__init__()
        self.linear = torch.nn.Linear(IN_FEATURES, OUT_FEATURES)
        with torch.no_grad():
            for o in range(OUT_FEATURES):
                self.linear.bias[o] = bias(o)
                for k in range(IN_FEATURES):
                    self.linear.weight[o, k] = weight(o, k)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        # flatten in (channel, row, column) order; a wrong input size fails in the matmul
        return self.linear(x.flatten(1))


def main():
    out = pathlib.Path(__file__).resolve().parent.parent / "tests/data/encoders/tiny_linear.pt"
    out.parent.mkdir(parents=True, exist_ok=True)
    module = torch.jit.script(TinyLinear().eval())
    module.save(str(out))
    print(f"wrote {out} ({out.stat().st_size} bytes)")


if __name__ == "__main__":
    main()
