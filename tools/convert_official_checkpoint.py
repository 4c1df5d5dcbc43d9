#!/usr/bin/env python3
"""Convert the official handpose-virtualview checkpoints into a HandView model bundle.

  tools/convert_official_checkpoint.py --teacher T.pth [--student S.pth] --dataset nyu|icvl --out DIR [--half]

T.pth is a teacher checkpoint of train_a2j.py (MultiviewA2J: A2J + confidence net, e.g. 25select3.pth),
S.pth a student checkpoint of view_select_a2j.py (ConfNet, e.g. 25select3_light.pth). The bundle holds
model.json, teacher.safetensors and student.safetensors under the official key names.

Safety: checkpoints downloaded from the internet are pickles, which can run code when loaded. This tool
loads them with torch.load(..., weights_only=True, map_location='cpu'), which only rebuilds tensors and
plain containers and refuses anything else, so no code inside a file ever runs. Older torch versions
(1.13) reject some plain values in weights_only mode (floats, e.g. the stored error); the tool then
retries with an unpickler that allows nothing but tensor rebuilding and OrderedDict, and refuses every
other global, which is just as safe.

Needs python3 and torch only.
"""
import argparse
import hashlib
import json
import collections
import io
import os
import pickle
import struct
import zipfile
import sys

DATASETS = {
    # joint layout, camera preset, cube (mm), joints
    "nyu": ("nyu14", "nyu", [280, 280, 280], 14),
    "icvl": ("icvl16", "icvl", [220, 220, 220], 16),
}


def fail(message):
    print(f"convert_official_checkpoint: {message}", file=sys.stderr)
    sys.exit(1)


_STORAGE_DTYPES = {
    "FloatStorage": "float32", "HalfStorage": "float16", "BFloat16Storage": "bfloat16", "DoubleStorage": "float64",
    "LongStorage": "int64", "IntStorage": "int32", "ShortStorage": "int16", "CharStorage": "int8",
    "ByteStorage": "uint8", "BoolStorage": "bool",
}


class _StorageKind:
    def __init__(self, dtype):
        self.dtype = dtype


def _rebuild_tensor(storage, offset, size, stride, *unused):
    import torch

    return torch.as_strided(storage, size, stride, offset).clone()


class _AllowlistUnpickler(pickle.Unpickler):
    """Resolves only what a state-dict checkpoint needs, to our own tensor rebuilding; anything else
    (os.system, any class) is refused before it can run."""

    def find_class(self, module, name):
        import torch

        if module == "collections" and name == "OrderedDict":
            return collections.OrderedDict
        if module == "torch._utils" and name == "_rebuild_tensor_v2":
            return _rebuild_tensor
        if module == "torch._utils" and name == "_rebuild_parameter":
            return lambda data, *unused: data
        if module == "torch" and name in _STORAGE_DTYPES:
            return _StorageKind(getattr(torch, _STORAGE_DTYPES[name]))
        raise pickle.UnpicklingError(f"refused global {module}.{name}")


def _load_allowlisted(path):
    """torch.save's zip format read by hand (torch 1.13 ignores a custom pickle_module when weights_only is off)."""
    import torch

    with zipfile.ZipFile(path) as archive:
        pickles = [n for n in archive.namelist() if n.endswith("data.pkl")]
        if len(pickles) != 1:
            raise pickle.UnpicklingError("not a torch.save zip archive")
        prefix = pickles[0][: -len("data.pkl")]

        def persistent_load(pid):
            if not (isinstance(pid, tuple) and len(pid) == 5 and pid[0] == "storage" and isinstance(pid[1], _StorageKind)):
                raise pickle.UnpicklingError(f"unexpected persistent id {pid!r}")
            data = bytearray(archive.read(f"{prefix}data/{pid[2]}"))
            return torch.frombuffer(data, dtype=pid[1].dtype) if data else torch.empty(0, dtype=pid[1].dtype)

        unpickler = _AllowlistUnpickler(io.BytesIO(archive.read(pickles[0])))
        unpickler.persistent_load = persistent_load
        return unpickler.load()


def load_state(path, what):
    import torch

    if not os.path.isfile(path):
        fail(f"{path}: no such file")
    try:
        checkpoint = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as first:
        try:
            checkpoint = _load_allowlisted(path)
        except Exception as error:  # the unpickler names what it refused
            fail(f"{path}: cannot load the {what} checkpoint safely ({error}; weights_only: {first})")
    state = checkpoint.get("model_state_dict", checkpoint) if isinstance(checkpoint, dict) else None
    if not isinstance(state, dict) or not state:
        fail(f"{path}: holds no model_state_dict")
    # DataParallel checkpoints prefix every key with 'module.'.
    return {(k[7:] if k.startswith("module.") else k): v for k, v in state.items()}


def write_safetensors(path, tensors, metadata, half):
    """Our own writer: u64-LE header length, space-padded JSON header, tensors aligned to their element size."""
    import torch

    names = {torch.float32: "F32", torch.float16: "F16", torch.bfloat16: "BF16", torch.int64: "I64"}
    header, blobs, offset = {"__metadata__": metadata}, [], 0
    for name, tensor in tensors.items():
        tensor = tensor.detach().cpu().contiguous()
        if tensor.is_floating_point():
            tensor = tensor.to(torch.float16 if half else torch.float32)
        if tensor.dtype not in names:
            fail(f"tensor {name} has dtype {tensor.dtype}, which a bundle cannot hold")
        size = tensor.element_size()
        pad = (-offset) % size
        blobs.append(b"\0" * pad)
        offset += pad
        data = tensor.numpy().tobytes() if tensor.dtype != torch.bfloat16 else tensor.view(torch.int16).numpy().tobytes()
        header[name] = {"dtype": names[tensor.dtype], "shape": list(tensor.shape), "data_offsets": [offset, offset + len(data)]}
        blobs.append(data)
        offset += len(data)
    text = json.dumps(header, separators=(",", ":")).encode()
    text += b" " * ((-len(text)) % 8)
    with open(path + ".part", "wb") as out:
        out.write(struct.pack("<Q", len(text)))
        out.write(text)
        for blob in blobs:
            out.write(blob)
    os.replace(path + ".part", path)


def sha256(path):
    digest = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            digest.update(chunk)
    return digest.hexdigest()


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--teacher", required=True, help="teacher checkpoint (.pth) of train_a2j.py")
    parser.add_argument("--student", help="student checkpoint (.pth) of view_select_a2j.py")
    parser.add_argument("--dataset", required=True, choices=sorted(DATASETS))
    parser.add_argument("--out", required=True, help="bundle folder to write")
    parser.add_argument("--name", help="bundle name (default: from the file names)")
    parser.add_argument("--half", action="store_true", help="store weights as F16 (half the size)")
    args = parser.parse_args()

    layout, camera, cube, joints = DATASETS[args.dataset]
    teacher = load_state(args.teacher, "teacher")
    bad = [k for k in teacher if not (k.startswith("a2j.") or k.startswith("conf_fuse_net."))]
    if bad:
        fail(f"{args.teacher}: not a MultiviewA2J checkpoint (unexpected key {bad[0]})")
    out_channels = teacher.get("a2j.classificationModel.output.bias")
    if out_channels is None or out_channels.shape[0] != 16 * joints:
        fail(f"{args.teacher}: its heads predict {out_channels.shape[0] // 16 if out_channels is not None else '?'} "
             f"joints, {args.dataset} has {joints}")
    student = load_state(args.student, "student") if args.student else None
    if student is not None:
        bad = [k for k in student if not (k.startswith("resnet.") or k.startswith("fc."))]
        if bad:
            fail(f"{args.student}: not a ConfNet checkpoint (unexpected key {bad[0]})")

    os.makedirs(args.out, exist_ok=True)
    metadata = {"producer": "tools/convert_official_checkpoint.py", "source": os.path.basename(args.teacher)}
    write_safetensors(os.path.join(args.out, "teacher.safetensors"), teacher, metadata, args.half)
    networks = {"teacher": "teacher.safetensors"}
    source = {"kind": "official-checkpoint", "teacher": os.path.basename(args.teacher),
              "teacher_sha256": sha256(args.teacher)}
    if student is not None:
        write_safetensors(os.path.join(args.out, "student.safetensors"), student,
                          dict(metadata, source=os.path.basename(args.student)), args.half)
        networks["student"] = "student.safetensors"
        source.update(student=os.path.basename(args.student), student_sha256=sha256(args.student))
    name = args.name or os.path.splitext(os.path.basename(args.teacher))[0]
    manifest = {
        "format": "handview-model-bundle", "version": 1, "name": f"official-{args.dataset}-{name}",
        "description": "Converted from the official handpose-virtualview checkpoint",
        "joint_layout": layout, "camera": camera, "cube_mm": cube, "backbone": "resnet50", "views": 25,
        "networks": networks, "random_weights": False, "source": source,
    }
    with open(os.path.join(args.out, "model.json"), "w") as f:
        json.dump(manifest, f, indent=2)
        f.write("\n")
    print(f"wrote {args.out}: {len(teacher)} teacher tensors" + (f", {len(student)} student tensors" if student else ""))


if __name__ == "__main__":
    main()
