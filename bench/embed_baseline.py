#!/usr/bin/env python3
"""Sentence-embedding benchmark: sil (Rust, candle) beside Python sentence-transformers.

Runs the same workload in both, on the same model files ($SIL_HOME/models/{minilm,mpnet}),
with the same number of threads, and writes bench/results/embed.md (+ embed.json):

- single-sentence latency: one short (8-word) command, embedded alone, 10 warm-up calls,
  then --runs timed calls -> p50, p99;
- throughput: the 64 reference sentences (testdata/embeddings/sentences.json), batch size 32,
  best of 3 passes -> sentences/s;
- peak RSS (ru_maxrss for Python, one process per model; VmHWM for sil, both models in one process).

sil runs once per --precision (default: f32, then auto = bf16 on CPUs with AMX); every run gets its
own table, with the goals, beside the same sentence-transformers numbers.

Usage:  python3 bench/embed_baseline.py [--threads 2] [--runs 100] [--precision f32 auto]
It creates its own virtual environment (bench/.venv) with sentence-transformers on first use,
and builds `sil` in release mode if target/release/sil is missing.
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
PIP_PACKAGES = ["sentence-transformers"]

# Goals of issue 2, as ratios sil / sentence-transformers (latency) or absolute.
LATENCY_GOAL = 0.9
THROUGHPUT_GOAL = 3.0
RSS_GOAL_MB = 1200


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


def worker(model: str, threads: int, runs: int, warmup: int, passes: int) -> None:
    """Runs inside the venv: one model, prints one JSON object."""
    os.environ["HF_HUB_OFFLINE"] = "1"
    import torch
    import sentence_transformers
    from sentence_transformers import SentenceTransformer

    torch.set_num_threads(threads)
    sentences = json.loads(SENTENCES.read_text(encoding="utf-8"))
    t0 = time.perf_counter()
    m = SentenceTransformer(str(sil_home() / "models" / model), device="cpu")
    load_s = time.perf_counter() - t0
    for _ in range(warmup):
        m.encode([SHORT_COMMAND])
    times = []
    for _ in range(runs):
        t = time.perf_counter()
        m.encode([SHORT_COMMAND])
        times.append((time.perf_counter() - t) * 1e3)
    times.sort()
    m.encode(sentences, batch_size=32)
    best = float("inf")
    for _ in range(passes):
        t = time.perf_counter()
        m.encode(sentences, batch_size=32)
        best = min(best, time.perf_counter() - t)
    pct = lambda p: times[min(len(times) - 1, round(p / 100 * (len(times) - 1)))]
    print(json.dumps({
        "model": model, "load_s": load_s,
        "single_p50_ms": pct(50), "single_p99_ms": pct(99), "single_mean_ms": sum(times) / len(times),
        "single_runs": runs, "throughput_sents_per_s": len(sentences) / best,
        "throughput_sentences": len(sentences),
        "peak_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
        "versions": {"torch": torch.__version__, "sentence-transformers": sentence_transformers.__version__,
                     "python": platform.python_version()},
    }))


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
    ap.add_argument("--precision", nargs="+", default=["f32", "auto"], choices=["f32", "auto", "bf16"],
                    help="sil's linear-layer arithmetic, one run each")
    ap.add_argument("--worker", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.worker:
        worker(args.worker, args.threads, args.runs, args.warmup, args.passes)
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
    st = {}
    for model in ("minilm", "mpnet"):
        print(f"sentence-transformers: {model} ...", file=sys.stderr)
        out = subprocess.run([str(py), __file__, "--worker", model, "--threads", str(args.threads), *common],
                             env=env, check=True, capture_output=True, text=True).stdout
        st[model] = json.loads(out.strip().splitlines()[-1])
    RESULTS.mkdir(parents=True, exist_ok=True)
    sil_json = RESULTS / "embed-sil.json"
    sil = []
    for precision in args.precision:
        print(f"sil ({precision}): minilm, mpnet ...", file=sys.stderr)
        subprocess.run([str(exe), "--precision", precision, "bench", "embed", "--model", "minilm", "mpnet",
                        *common, "--json", str(sil_json)], env=env, check=True)
        sil.append(json.loads(sil_json.read_text()))
        sil_json.unlink()
    load_after = os.getloadavg()
    rustc = subprocess.run(["rustc", "--version"], capture_output=True, text=True).stdout.strip()
    report = {"machine": {"cpu": cpu_name(), "cores": os.cpu_count(), "threads": args.threads,
                          "loadavg_before": load_before, "loadavg_after": load_after,
                          "kernel": platform.release(), "rustc": rustc},
              "sentence_transformers": st, "sil": sil}
    (RESULTS / "embed.json").write_text(json.dumps(report, indent=2) + "\n")
    write_markdown(report)
    print((RESULTS / "embed.md").read_text())


def table(st: dict, sil: dict) -> str:
    """One sil run beside sentence-transformers, with the goals."""
    by_model = {x["model"]: x for x in sil["models"]}
    rows = ["| model | metric | sentence-transformers | sil | ratio | goal | met |", "|---|---|---|---|---|---|---|"]
    ok = lambda b: "yes" if b else "**no**"
    for model in ("minilm", "mpnet"):
        a, b = st[model], by_model[model]
        for key, label in (("single_p50_ms", "latency p50 (ms)"), ("single_p99_ms", "latency p99 (ms)")):
            ratio = b[key] / a[key]
            goal = f"≤ {LATENCY_GOAL}×" if key == "single_p50_ms" else ""
            met = ok(ratio <= LATENCY_GOAL) if goal else ""
            rows.append(f"| {model} | {label} | {a[key]:.2f} | {b[key]:.2f} | {ratio:.2f}× | {goal} | {met} |")
        ratio = b["throughput_sents_per_s"] / a["throughput_sents_per_s"]
        rows.append(f"| {model} | throughput, 64 sentences, batch 32 (sent/s) | {a['throughput_sents_per_s']:.1f} | "
                    f"{b['throughput_sents_per_s']:.1f} | {ratio:.2f}× | ≥ {THROUGHPUT_GOAL}× | {ok(ratio >= THROUGHPUT_GOAL)} |")
        rows.append(f"| {model} | peak RSS (MB) | {a['peak_rss_mb']:.0f} (this model alone) | "
                    f"{b['rss_after_mb']:.0f} (RSS after it ran) | | | |")
    rows.append(f"| both | peak RSS, both models loaded, benchmark done (MB) | | {sil['peak_rss_mb']:.0f} | | "
                f"≤ {RSS_GOAL_MB} MB | {ok(sil['peak_rss_mb'] <= RSS_GOAL_MB)} |")
    return "\n".join(rows) + "\n"


def write_markdown(r: dict) -> None:
    st, runs, m = r["sentence_transformers"], r["sil"], r["machine"]
    v = next(iter(st.values()))["versions"]
    tables = "\n".join(
        f"### sil with {run.get('precision', 'f32')} linear layers\n\n" + table(st, run) for run in runs)
    text = f"""# Sentence-embedding benchmark: sil (candle) vs sentence-transformers

Written by `python3 bench/embed_baseline.py --threads {m['threads']}` — both sides in one run, same model
files, same thread count, same workload (see the script's docstring).

Machine: {m['cpu']}, {m['cores']} cores, {m['threads']} compute threads; Linux {m['kernel']};
load average before {m['loadavg_before'][0]:.2f}, after {m['loadavg_after'][0]:.2f}.
Python side: torch {v['torch']}, sentence-transformers {v['sentence-transformers']}, Python {v['python']}.
Rust side: {m['rustc']}, candle 0.11.1, `target/release/sil bench embed`.

Latency: "{runs[0]['short_command']}" embedded alone, {st['minilm']['single_runs']} timed calls after warm-up.
Ratios are sil / sentence-transformers (float32 on the CPU). sil ran once per precision, one after the
other: f32 matches sentence-transformers' arithmetic; bf16 (AMX tiles) stays within cosine 0.99995 of it
(`crates/sil-models/tests/reference_embeddings.rs`). sentence-transformers ran in float32 only (torch's
bf16 autocast was not measured).

""" + tables
    (RESULTS / "embed.md").write_text(text)


if __name__ == "__main__":
    main()
