#!/usr/bin/env python3
"""Exports LIV's or CLIP's image tower as TorchScript for lagea's `torchscript:FILE` encoder.

Run once where PyTorch, the model's Python package and its weights are (not needed by lagea):

    python3 tools/export_image_tower.py --model liv --out liv_rn50.pt         # pip install LIV
    python3 tools/export_image_tower.py --model clip:RN50 --out clip_rn50.pt  # pip install clip

The exported module takes what lagea feeds it: float (batch x 3 x 224 x 224), already centre
cropped, resized and CLIP-normalised (encoder config torchscript.preprocess: crop=centre,
size=224, normalise=clip, the defaults), and returns (batch x dim) float embeddings (LIV and CLIP
RN50: 1024). It is traced on the CPU in float32, so it loads in libtorch without CUDA.
"""
import argparse

import torch


class ImageTower(torch.nn.Module):
    """encode_image of a CLIP-style model, without the Python-side preprocessing."""

    def __init__(self, clip_model):
        super().__init__()
        self.clip_model = clip_model

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.clip_model.encode_image(x).float()


def load_clip_model(name: str):
    if name == "liv":
        from liv import load_liv  # LIV wraps a CLIP RN50 (liv/models/model_liv.py)

        liv = load_liv()
        liv = getattr(liv, "module", liv)  # load_liv returns a DataParallel wrapper
        return liv.model
    if name.startswith("clip:"):
        import clip

        model, _ = clip.load(name[len("clip:"):], device="cpu", jit=False)
        return model
    raise SystemExit(f"--model {name!r}: expected liv or clip:NAME (e.g. clip:RN50)")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model", required=True, help="liv or clip:NAME")
    parser.add_argument("--out", required=True, help="TorchScript file to write")
    parser.add_argument("--size", type=int, default=224, help="input side the tower expects")
    args = parser.parse_args()

    tower = ImageTower(load_clip_model(args.model).float().cpu()).eval()
    example = torch.zeros(2, 3, args.size, args.size)
    with torch.no_grad():
        traced = torch.jit.trace(tower, example)
        reference = tower(example)
        check = traced(example)
    if not torch.allclose(reference, check, atol=1e-5):
        raise SystemExit("traced module disagrees with the eager one")
    traced.save(args.out)
    print(f"wrote {args.out}: (batch x 3 x {args.size} x {args.size}) -> (batch x "
          f"{check.shape[1]})")


if __name__ == "__main__":
    main()
