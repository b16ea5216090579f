#!/usr/bin/env python3
"""Sentence-embedding benchmark: sil (Rust, candle) beside Python sentence-transformers.

Runs the same workload in both, on the same model files ($SIL_HOME/models/{minilm,mpnet}),
with the same number of threads, and writes bench/results/embed.md (+ embed.json):

- single-sentence latency: one short (8-word) command, embedded alone, 10 warm-up calls,
  then --runs timed calls -> p50, p99;
- throughput: the 64 reference sentences (testdata/embeddings/sentences.json), batch size 32,
  best of 3 passes -> sentences/s;
- peak RSS (ru_maxrss for Python, one process per model; VmHWM for sil, both models in one process).

- accuracy: the least cosine against sentence-transformers' embeddings of the 64 sentences as
  testdata/embeddings/ pins them, each sentence embedded alone and all in one batched call.

ONNX Runtime's CPU provider runs the same models exported with torch.onnx from the same weights, in
f32 and with dynamic int8 quantisation, with sil's batch plan. sil runs once per --precision
(default: f32, int8, then auto = bf16 on CPUs with AMX, int8 with VNNI, f32 elsewhere).

Usage:  python3 bench/embed_baseline.py [--threads 2] [--runs 100] [--precision f32 int8 auto]
It creates its own virtual environment (bench/.venv) with sentence-transformers and onnxruntime on
first use, and builds `sil` in release mode if target/release/sil is missing.
"""
import argparse
import json
import os
import platform
import resource
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
VENV = ROOT / "bench" / ".venv"
RESULTS = ROOT / "bench" / "results"
SENTENCES = ROOT / "testdata" / "embeddings" / "sentences.json"
SHORT_COMMAND = "Please drive to the kitchen and come back."  # the same as `sil bench embed`
PIP_PACKAGES = ["sentence-transformers", "onnxruntime", "onnx"]

# Goals of issue 2, as ratios sil / sentence-transformers (latency) or absolute; issue 24's are in goals().
LATENCY_GOAL = 0.9
THROUGHPUT_GOAL = 3.0
RSS_GOAL_MB = 700


def sil_home() -> Path:
    if os.environ.get("SIL_HOME"):
        return Path(os.environ["SIL_HOME"])
    if os.environ.get("XDG_DATA_HOME"):
        return Path(os.environ["XDG_DATA_HOME"]) / "sil"
    return Path.home() / ".local" / "share" / "sil"


def ensure_venv() -> Path:
    py = VENV / "bin" / "python"
    if not py.exists():
        print(f"creating {VENV} with {' '.join(PIP_PACKAGES)} (one time) ...", file=sys.stderr)
        subprocess.run([sys.executable, "-m", "venv", str(VENV)], check=True)
        subprocess.run([str(py), "-m", "pip", "install", "-q", *PIP_PACKAGES], check=True)
    return py


def load_sentences() -> list:
    return json.loads(SENTENCES.read_text(encoding="utf-8"))


def plan_batches(lengths: list, max_batch: int = 32, max_tokens: int = 4096) -> list:
    """crates/sil-models/src/batching.rs: sort by length, close a batch when full, over the
    token budget, or when the next sentence is under half the batch's longest."""
    order = sorted(range(len(lengths)), key=lambda i: (-lengths[i], i))
    batches, current = [], []
    for i in order:
        longest = lengths[current[0]] if current else lengths[i]
        fits = (len(current) < max_batch and (len(current) + 1) * longest <= max(max_tokens, longest)
                and lengths[i] * 2 >= longest)
        if current and not fits:
            batches.append(current)
            current = []
        current.append(i)
    if current:
        batches.append(current)
    return batches


def timed(fn, runs: int, warmup: int) -> list:
    for _ in range(warmup):
        fn()
    times = []
    for _ in range(runs):
        t = time.perf_counter()
        fn()
        times.append((time.perf_counter() - t) * 1e3)
    return sorted(times)


def summary(model: str, times: list, runs: int, sentences: list, best_s: float, load_s: float) -> dict:
    pct = lambda p: times[min(len(times) - 1, round(p / 100 * (len(times) - 1)))]
    return {"model": model, "load_s": load_s, "single_p50_ms": pct(50), "single_p99_ms": pct(99),
            "single_mean_ms": sum(times) / len(times), "single_runs": runs,
            "throughput_sents_per_s": len(sentences) / best_s, "throughput_sentences": len(sentences),
            "peak_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024}


def worker(model: str, threads: int, runs: int, warmup: int, passes: int, vectors: str) -> None:
    """Runs inside the venv: sentence-transformers, one model, prints one JSON object and
    writes its embeddings of the reference sentences (alone and batched) to `vectors`."""
    os.environ["HF_HUB_OFFLINE"] = "1"
    import torch
    import sentence_transformers
    from sentence_transformers import SentenceTransformer

    torch.set_num_threads(threads)
    sentences = load_sentences()
    t0 = time.perf_counter()
    m = SentenceTransformer(str(sil_home() / "models" / model), device="cpu")
    load_s = time.perf_counter() - t0
    times = timed(lambda: m.encode([SHORT_COMMAND]), runs, warmup)
    m.encode(sentences, batch_size=32)
    best = float("inf")
    for _ in range(passes):
        t = time.perf_counter()
        m.encode(sentences, batch_size=32)
        best = min(best, time.perf_counter() - t)
    Path(vectors).write_text(json.dumps({
        "single": [m.encode([s])[0].tolist() for s in sentences],
        "batched": m.encode(sentences, batch_size=32).tolist()}))
    out = summary(model, times, runs, sentences, best, load_s)
    out["versions"] = {"torch": torch.__version__, "sentence-transformers": sentence_transformers.__version__,
                       "python": platform.python_version()}
    print(json.dumps(out))


def export_onnx(model: str) -> Path:
    """The model's transformer with mean pooling and L2 normalisation, exported from the same
    weights with torch.onnx (once; kept under bench/.venv/onnx), and its dynamic int8 version."""
    import torch
    from sentence_transformers import SentenceTransformer

    folder = VENV / "onnx"
    folder.mkdir(exist_ok=True)
    path = folder / f"{model}.onnx"
    if path.exists():
        return path
    st = SentenceTransformer(str(sil_home() / "models" / model), device="cpu")
    hf = st[0].auto_model.eval()

    class Pooled(torch.nn.Module):
        def __init__(self):
            super().__init__()
            self.hf = hf

        def forward(self, input_ids, attention_mask):
            h = self.hf(input_ids=input_ids, attention_mask=attention_mask).last_hidden_state
            mask = attention_mask.unsqueeze(-1).to(h.dtype)
            pooled = (h * mask).sum(1) / mask.sum(1).clamp(min=1e-9)
            return torch.nn.functional.normalize(pooled, p=2, dim=1)

    ids = st.tokenizer(["go to the kitchen", "a longer sentence for the export"], padding=True,
                       return_tensors="pt")
    torch.onnx.export(Pooled().eval(), (ids["input_ids"], ids["attention_mask"]), str(path),
                      input_names=["input_ids", "attention_mask"], output_names=["embedding"],
                      dynamic_axes={"input_ids": {0: "batch", 1: "seq"},
                                    "attention_mask": {0: "batch", 1: "seq"}, "embedding": {0: "batch"}},
                      opset_version=17, dynamo=False)
    from onnxruntime.quantization import QuantType, quantize_dynamic
    quantize_dynamic(str(path), str(folder / f"{model}-int8.onnx"), weight_type=QuantType.QInt8)
    return path


def worker_ort(model: str, variant: str, threads: int, runs: int, warmup: int, passes: int,
               vectors: str) -> None:
    """Runs inside the venv: ONNX Runtime's CPU provider, one model in f32 or dynamic int8, the
    same tokenizer, sentences and batch plan as sil; prints one JSON object, writes vectors."""
    os.environ["HF_HUB_OFFLINE"] = "1"
    import numpy as np
    import onnxruntime as ort
    from transformers import AutoTokenizer

    sentences = load_sentences()
    path = export_onnx(model)
    if variant == "int8":
        path = path.with_name(f"{model}-int8.onnx")
    so = ort.SessionOptions()
    so.intra_op_num_threads = threads
    so.inter_op_num_threads = 1
    so.execution_mode = ort.ExecutionMode.ORT_SEQUENTIAL
    t0 = time.perf_counter()
    session = ort.InferenceSession(str(path), so, providers=["CPUExecutionProvider"])
    folder = sil_home() / "models" / model
    tok = AutoTokenizer.from_pretrained(str(folder))
    max_len = json.loads((folder / "sentence_bert_config.json").read_text())["max_seq_length"]
    load_s = time.perf_counter() - t0

    def embed(texts: list) -> np.ndarray:
        enc = tok(texts, padding=True, truncation=True, max_length=max_len, return_tensors="np")
        return session.run(None, {"input_ids": enc["input_ids"].astype(np.int64),
                                  "attention_mask": enc["attention_mask"].astype(np.int64)})[0]

    lengths = [len(tok(s, truncation=True, max_length=max_len)["input_ids"]) for s in sentences]
    plan = plan_batches(lengths)

    def embed_all() -> list:
        out = [None] * len(sentences)
        for batch in plan:
            for i, v in zip(batch, embed([sentences[i] for i in batch])):
                out[i] = v
        return out

    times = timed(lambda: embed([SHORT_COMMAND]), runs, warmup)
    embed_all()
    best = float("inf")
    for _ in range(passes):
        t = time.perf_counter()
        embed_all()
        best = min(best, time.perf_counter() - t)
    Path(vectors).write_text(json.dumps({"single": [embed([s])[0].tolist() for s in sentences],
                                         "batched": [v.tolist() for v in embed_all()]}))
    out = summary(model, times, runs, sentences, best, load_s)
    out["versions"] = {"onnxruntime": ort.__version__}
    print(json.dumps(out))


def reference_vectors(model: str) -> dict:
    """sentence-transformers' embeddings of the 64 sentences as testdata/embeddings/ pins them
    (written by its gen_reference.py from the models' complete upstream folders), the yardstick of
    every row, the live sentence-transformers run included."""
    items = json.loads((SENTENCES.parent / f"{model}.json").read_text(encoding="utf-8"))["items"]
    vectors = [item["embedding"] for item in items]
    return {"single": vectors, "batched": vectors}


def min_cosine(got: dict, want: dict) -> dict:
    """Least cosine of each embedding against sentence-transformers' (alone, batched)."""
    def cos(a, b):
        dot = sum(x * y for x, y in zip(a, b))
        na = sum(x * x for x in a) ** 0.5
        nb = sum(y * y for y in b) ** 0.5
        return dot / (na * nb)
    return {how: min(cos(a, b) for a, b in zip(got[how], want[how])) for how in ("single", "batched")}


def sil_binary() -> Path:
    exe = ROOT / "target" / "release" / "sil"
    if not exe.exists():
        print("building sil (release) ...", file=sys.stderr)
        subprocess.run(["cargo", "build", "--release", "-p", "sil-cli"], cwd=ROOT, check=True)
    return exe


def cpu_name() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--runs", type=int, default=100)
    ap.add_argument("--warmup", type=int, default=10)
    ap.add_argument("--passes", type=int, default=3)
    ap.add_argument("--precision", nargs="+", default=["f32", "int8", "auto"],
                    choices=["f32", "auto", "bf16", "int8"], help="sil's linear-layer arithmetic, one run each")
    ap.add_argument("--worker", help=argparse.SUPPRESS)
    ap.add_argument("--ort", choices=["f32", "int8"], help=argparse.SUPPRESS)
    ap.add_argument("--vectors", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.worker:
        if args.ort:
            worker_ort(args.worker, args.ort, args.threads, args.runs, args.warmup, args.passes, args.vectors)
        else:
            worker(args.worker, args.threads, args.runs, args.warmup, args.passes, args.vectors)
        return

    exe = sil_binary()
    # Both models must be present: `sil models fetch` is the one way to get them.
    for model in ("minilm", "mpnet"):
        subprocess.run([str(exe), "models", "fetch", "--model", model], check=True, stdout=subprocess.DEVNULL)
    py = ensure_venv()
    load_before = os.getloadavg()
    env = dict(os.environ, SIL_THREADS=str(args.threads), OMP_NUM_THREADS=str(args.threads),
               MKL_NUM_THREADS=str(args.threads), TOKENIZERS_PARALLELISM="false")
    common = ["--runs", str(args.runs), "--warmup", str(args.warmup), "--passes", str(args.passes)]
    RESULTS.mkdir(parents=True, exist_ok=True)
    scratch = RESULTS / "embed-vectors.json"
    rows = {"minilm": {}, "mpnet": {}}
    reference = {model: reference_vectors(model) for model in rows}
    for model in ("minilm", "mpnet"):
        for name, extra in (("sentence-transformers f32", []), ("ONNX Runtime f32", ["--ort", "f32"]),
                            ("ONNX Runtime int8 (dynamic)", ["--ort", "int8"])):
            print(f"{name}: {model} ...", file=sys.stderr)
            out = subprocess.run([str(py), __file__, "--worker", model, "--threads", str(args.threads), *common,
                                  "--vectors", str(scratch), *extra],
                                 env=env, check=True, capture_output=True, text=True).stdout
            row = json.loads(out.strip().splitlines()[-1])
            vectors = json.loads(scratch.read_text())
            row["min_cosine"] = min_cosine(vectors, reference[model])
            rows[model][name] = row
    sil_json = RESULTS / "embed-sil.json"
    sil = []
    for precision in args.precision:
        print(f"sil ({precision}): minilm, mpnet ...", file=sys.stderr)
        subprocess.run([str(exe), "--precision", precision, "bench", "embed", "--model", "minilm", "mpnet",
                        *common, "--json", str(sil_json), "--vectors", str(scratch)], env=env, check=True)
        run = json.loads(sil_json.read_text())
        vectors = json.loads(scratch.read_text())
        for m in run["models"]:
            m["min_cosine"] = min_cosine(vectors[m["model"]], reference[m["model"]])
            rows[m["model"]][f"sil {run['precision']} (--precision {precision})"] = m
        sil.append(run)
        sil_json.unlink()
    scratch.unlink()
    load_after = os.getloadavg()
    rustc = subprocess.run(["rustc", "--version"], capture_output=True, text=True).stdout.strip()
    report = {"machine": {"cpu": cpu_name(), "cores": os.cpu_count(), "threads": args.threads,
                          "loadavg_before": load_before, "loadavg_after": load_after,
                          "kernel": platform.release(), "rustc": rustc},
              "rows": rows, "sil": sil}
    (RESULTS / "embed.json").write_text(json.dumps(report, indent=2) + "\n")
    write_markdown(report)
    print((RESULTS / "embed.md").read_text())


def table(rows: dict) -> str:
    """Every implementation of one model, side by side."""
    out = ["| implementation | latency p50 (ms) | p99 (ms) | throughput, 64 sentences (sent/s) | "
           "min cosine alone | min cosine batched | peak RSS (MB) |", "|---|---|---|---|---|---|---|"]
    for name, r in rows.items():
        rss = r.get("peak_rss_mb", r.get("rss_after_mb"))
        out.append(f"| {name} | {r['single_p50_ms']:.2f} | {r['single_p99_ms']:.2f} | "
                   f"{r['throughput_sents_per_s']:.1f} | {r['min_cosine']['single']:.6f} | "
                   f"{r['min_cosine']['batched']:.6f} | {rss:.0f} |")
    return "\n".join(out) + "\n"


def goals(report: dict) -> str:
    """The goals of issues 2 and 24, each checked on this run's rows."""
    ok = lambda b: "yes" if b else "**no**"
    out = ["| model | goal | measured | met |", "|---|---|---|---|"]
    for model, rows in report["rows"].items():
        st, ort = rows["sentence-transformers f32"], rows["ONNX Runtime f32"]
        for name, r in rows.items():
            if not name.startswith("sil "):
                continue
            lat = r["single_p50_ms"] / ort["single_p50_ms"]
            thr = r["throughput_sents_per_s"] / ort["throughput_sents_per_s"]
            cos = min(r["min_cosine"].values())
            if name.startswith("sil f32"):
                out.append(f"| {model} | {name}: p50 ≤ 1.0× ONNX Runtime f32 | {lat:.2f}× | {ok(lat <= 1.0)} |")
                out.append(f"| {model} | {name}: throughput ≥ 1.0× ONNX Runtime f32 | {thr:.2f}× | {ok(thr >= 1.0)} |")
            if name.startswith("sil int8"):
                out.append(f"| {model} | {name}: min cosine ≥ 0.999 | {cos:.6f} | {ok(cos >= 0.999)} |")
                out.append(f"| {model} | {name}: p50 ≤ 0.6× ONNX Runtime f32 | {lat:.2f}× | {ok(lat <= 0.6)} |")
            st_lat = r["single_p50_ms"] / st["single_p50_ms"]
            st_thr = r["throughput_sents_per_s"] / st["throughput_sents_per_s"]
            out.append(f"| {model} | {name}: p50 ≤ {LATENCY_GOAL}× sentence-transformers | {st_lat:.2f}× | "
                       f"{ok(st_lat <= LATENCY_GOAL)} |")
            out.append(f"| {model} | {name}: throughput ≥ {THROUGHPUT_GOAL}× sentence-transformers | "
                       f"{st_thr:.2f}× | {ok(st_thr >= THROUGHPUT_GOAL)} |")
    for run in report["sil"]:
        rss = run["peak_rss_mb"]
        out.append(f"| both | sil {run['precision']}: peak RSS, both models loaded ≤ {RSS_GOAL_MB} MB | "
                   f"{rss:.0f} MB | {ok(rss <= RSS_GOAL_MB)} |")
    return "\n".join(out) + "\n"


def write_markdown(r: dict) -> None:
    m = r["machine"]
    v = r["rows"]["minilm"]["sentence-transformers f32"]["versions"]
    ort = r["rows"]["minilm"]["ONNX Runtime f32"]["versions"]["onnxruntime"]
    tables = "\n".join(f"### {model}\n\n" + table(rows) for model, rows in r["rows"].items())
    text = f"""# Sentence-embedding benchmark: sil beside sentence-transformers and ONNX Runtime

Written by `python3 bench/embed_baseline.py --threads {m['threads']}` — every row in one run, same model
files, same thread count, same sentences (see the script's docstring).

Machine: {m['cpu']}, {m['cores']} cores, {m['threads']} compute threads; Linux {m['kernel']};
load average before {m['loadavg_before'][0]:.2f}, after {m['loadavg_after'][0]:.2f}.
Python side: torch {v['torch']}, sentence-transformers {v['sentence-transformers']}, onnxruntime {ort},
Python {v['python']}. ONNX models exported from the same weights with `torch.onnx` (transformer, mean
pooling, normalisation), int8 by `onnxruntime.quantization.quantize_dynamic` (QInt8 weights).
Rust side: {m['rustc']}, `target/release/sil --precision P bench embed`.

Latency: "{r['sil'][0]['short_command']}" embedded alone, {r['sil'][0]['models'][0]['single_runs']} timed
calls after warm-up. Throughput: the 64 reference sentences, best of the passes; sil and ONNX Runtime
use sil's length-grouped batch plan (batches of ≤ 32 sentences, ≤ 4096 tokens), sentence-transformers its
own batches of 32. ONNX Runtime computes the padded batches (1345 tokens for the 959 real ones); sil
computes each sentence's own tokens only. Min cosine: the least cosine over the 64 sentences against sentence-transformers'
embedding of the same sentence as `testdata/embeddings/` pins it, each row's embedding made alone and in
the batched call. RSS: sentence-transformers and
ONNX Runtime one process per model (ru_maxrss); sil RSS after the model ran, both models in one process.

sentence-transformers' own row is below 1.0 because, loading the folder `sil models fetch` installs
(the pinned weights, tokenizer and configs, without `modules.json`), sentence-transformers 6.3 does not apply
`sentence_bert_config.json`'s `max_seq_length` and embeds the one long sentence (#56, 444 tokens) up to
512 tokens instead of 256 (MiniLM) / 384 (MPNet); the pinned reference came from the complete upstream
folders. Every other sentence agrees.

{tables}
## Goals

{goals(r)}"""
    (RESULTS / "embed.md").write_text(text)


if __name__ == "__main__":
    main()
