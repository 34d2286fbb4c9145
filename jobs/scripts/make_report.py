#!/usr/bin/python3
"""The page `benthic report` writes: one self-contained static HTML file from the manifest the
command gathered (report.json: the experiments and their jobs, the comparison, the figures, the
best organism of each group with its lineage and pictures).

  make_report.py REPORT.json --out report.html

Every picture is inlined as a base64 data URI (PNG) and the style sheet is in the page: it opens
from a mail attachment or a USB stick, without a server or a network. A small inline script
counts the pictures that loaded and writes the count into <body data-images-loaded=...
data-images-total=...> (what the test reads from Chromium's DOM).
"""
import argparse
import base64
import csv
import datetime
import html
import json
import os

STYLE = """
body { font-family: "DejaVu Sans", Helvetica, Arial, sans-serif; margin: 2em auto; max-width: 1100px;
       color: #222; line-height: 1.4; padding: 0 1em; }
h1 { font-size: 1.6em; margin-bottom: 0.2em; }
h2 { font-size: 1.25em; border-bottom: 1px solid #ccc; padding-bottom: 0.2em; margin-top: 2em; }
h3 { font-size: 1.05em; margin-top: 1.5em; }
table { border-collapse: collapse; margin: 0.5em 0 1em; font-size: 0.9em; }
th, td { border: 1px solid #ccc; padding: 0.25em 0.6em; text-align: right; }
th { background: #f2f2f2; }
td.text, th.text { text-align: left; }
.meta { color: #666; font-size: 0.9em; }
.warning { background: #fff4e0; border-left: 4px solid #e69f00; padding: 0.4em 0.8em; margin: 0.5em 0; }
figure { margin: 1em 0; }
figure img { max-width: 100%; border: 1px solid #eee; }
figure.wide img { max-width: 850px; width: 100%; }
figure.medium img { max-width: 480px; width: 100%; }
.pair { display: flex; flex-wrap: wrap; gap: 1em; }
.pair figure { flex: 1 1 45%; max-width: 49%; }
figcaption { font-size: 0.85em; color: #555; }
.row { display: flex; flex-wrap: wrap; gap: 1em; }
.row figure { flex: 1 1 320px; }
pre { background: #f7f7f7; padding: 0.6em; overflow-x: auto; font-size: 0.8em; max-height: 30em; }
details { margin: 0.5em 0; }
"""

SCRIPT = """
window.addEventListener("load", function () {
  var images = document.images, loaded = 0;
  for (var i = 0; i < images.length; i++)
    if (images[i].complete && images[i].naturalWidth > 0) loaded++;
  document.body.setAttribute("data-images-loaded", loaded);
  document.body.setAttribute("data-images-total", images.length);
});
"""


def e(text):
    return html.escape(str(text))


def image(path, alt, caption=None, wide=False, medium=False):
    with open(path, "rb") as f:
        data = base64.b64encode(f.read()).decode("ascii")
    kind = ' class="wide"' if wide else ' class="medium"' if medium else ""
    out = f'<figure{kind}><img alt="{e(alt)}" src="data:image/png;base64,{data}">'
    if caption:
        out += f"<figcaption>{e(caption)}</figcaption>"
    return out + "</figure>"


def number(value, digits=4):
    if value is None or value == "":
        return ""
    value = float(value)
    return f"{value:.{digits}g}"


def table(header, rows, text_columns=()):
    out = ["<table><tr>"]
    for i, h in enumerate(header):
        out.append(f'<th class="{"text" if i in text_columns else ""}">{e(h)}</th>')
    out.append("</tr>")
    for row in rows:
        out.append("<tr>")
        for i, cell in enumerate(row):
            out.append(f'<td class="{"text" if i in text_columns else ""}">{e(cell)}</td>')
        out.append("</tr>")
    out.append("</table>")
    return "".join(out)


def pngs(paths):
    return [p for p in paths if p.endswith(".png")]


FIGURE_CAPTIONS = {
    "survival": "Best survival per generation: median (thick step line), quartiles (band), each "
                "run (thin lines).",
    "final": "Best survival at the tests' generation: every run (points), median (bar), quartiles "
             "(box), with the pairwise tests.",
    "archive": "Novelty archive size per generation (groups with an archive).",
    "descriptors": "Nm0 descriptor space (survival x max cells): archive entries (or, without an "
                   "archive, every individual) coloured by generation; the final population circled.",
}


def caption_of(path):
    name = os.path.basename(path)
    if "-descriptors-" in name:
        return FIGURE_CAPTIONS["descriptors"]
    for key, caption in FIGURE_CAPTIONS.items():
        if name.endswith(f"-{key}.png"):
            return caption
    return None


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("manifest")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    with open(args.manifest) as f:
        m = json.load(f)
    c = m["comparison"]
    now = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    body = [f"<h1>{e(m['title'])}</h1>",
            f'<p class="meta">benthic {e(m["program_version"])} report, made {now} from '
            f'{e(", ".join(m["inputs"]))}.</p>']

    body.append("<h2>Groups</h2>")
    rows = []
    between = c.get("between", [])
    for g in c["groups"]:
        seeds = " ".join(str(r["seed"]) for r in g["runs"])
        gens = sorted({r["generations_done"] for r in g["runs"]})
        rows.append([g["label"], len(g["runs"]), seeds] +
                    [g.get("between", {}).get(k, "") for k in between] +
                    [", ".join(map(str, gens))])
    body.append(table(["group", "runs", "seeds"] + between + ["generations done"], rows,
                      text_columns=(0, 2)))
    body.append(f"<p>Grouped by {e(', '.join(c['grouped_by']))}."
                + (f" The groups' jobs differ in: {e(', '.join(c['between']))}." if c["between"]
                   else "") + "</p>")
    for w in c.get("warnings", []):
        body.append(f'<p class="warning">{e(w)}</p>')

    body.append("<h2>Comparison</h2>")
    if c.get("tests"):
        body.append(f"<h3>Pairwise tests at generation {c['generation']} (best survival)</h3>")
        rows = []
        for t in c["tests"]:
            kind = "paired by seed" if t["paired"] else "Welch, unpaired"
            rows.append([t["a"], t["b"], t["n_a"], t["n_b"], kind,
                         number(t.get("t")) if t["t_valid"] else "not tested",
                         number(t.get("t_dof")) if t["t_valid"] else "",
                         number(t.get("t_p_holm"), 3) if t["t_valid"] else "",
                         number(t.get("u")) if t["u_valid"] else "not tested",
                         number(t.get("u_p_holm"), 3) if t["u_valid"] else "",
                         number(t["a12"], 3)])
        body.append(table(["a", "b", "n a", "n b", "t-test", "t", "df", "p (Holm)", "U",
                           "p (Holm)", "A12"], rows, text_columns=(0, 1, 4)))
        body.append("<p class=meta>p-values Holm-corrected over the table; A12: P(a &gt; b), "
                    "ties counted half. \"not tested\": no degrees of freedom (fewer than 2 runs, "
                    "no variance) or every value tied.</p>")
    with open(m["quartiles_csv"], newline="") as f:
        quartiles = list(csv.DictReader(f))
    by_group = {}
    for q in quartiles:
        by_group.setdefault(q["group"], []).append(q)
    labels = [g["label"] for g in c["groups"]]
    generations = sorted({int(q["generation"]) for q in quartiles})
    rows = []
    for gen in generations:
        row = [gen]
        for label in labels:
            match = [q for q in by_group.get(label, []) if int(q["generation"]) == gen]
            row.append(f"{number(match[0]['median'])} [{number(match[0]['q1'])}, "
                       f"{number(match[0]['q3'])}]" if match else "")
        rows.append(row)
    body.append("<details><summary>Best survival per generation: median [q1, q3] over runs "
                f"({len(generations)} generations)</summary>")
    body.append(table(["generation"] + [f"{label} (n={len(g['runs'])})"
                                        for label, g in zip(labels, c["groups"])], rows))
    body.append("</details>")

    body.append("<h2>Figures</h2>")
    figures = pngs(m["figures"])
    main_figures = [p for p in figures if "-descriptors-" not in p]
    body.append('<div class="row">' + "".join(image(p, os.path.basename(p), caption_of(p))
                                              for p in main_figures) + "</div>")
    for p in figures:
        if "-descriptors-" in p:
            body.append(image(p, os.path.basename(p), caption_of(p), wide=True))

    body.append("<h2>Best organism of each group</h2>")
    for b in m["best"]:
        body.append(f"<h3>{e(b['group'])}: genome {b['id']} of run {e(b['run'])}, generation "
                    f"{b['generation']}</h3>")
        descriptor = b["descriptor"]
        shown = ", ".join(number(v) for v in descriptor[:10]) + (" ..." if len(descriptor) > 10
                                                                  else "")
        body.append(table(["survival", "made by", "descriptor", "run file"],
                          [[number(b["survival"], 8), b["operator"], shown, b["file"]]],
                          text_columns=(1, 2, 3)))
        pictures = pngs(b["pictures"])
        if pictures:
            body.append('<div class="pair">' + "".join(
                image(p, os.path.basename(p), "side (x-y) and top (x-z) views, on the axes of "
                      "every group's best; orange: in the mud, blue: in the water")
                for p in pictures[:4]) + "</div>")
        for p in pngs(b["lineage_figures"]):
            body.append(image(p, os.path.basename(p), "survival and cells along its lineage "
                              "(first parents), operators marked; grey: the run's best and median",
                              medium=True))
        with open(b["lineage_csv"], newline="") as f:
            lineage = list(csv.DictReader(f))
        body.append(f"<details><summary>Lineage table ({len(lineage)} ancestors)</summary>")
        body.append(table(["generation", "id", "operator", "parents", "survival", "cells",
                           "novelty"],
                          [[r["generation"], r["id"],
                            r["operator"] + (" (reused)" if r["reused"] == "1" else ""),
                            " ".join(p for p in (r["parent_1"], r["parent_2"]) if p != "0"),
                            number(r["survival"], 8), r["cells"], number(r["novelty"])]
                           for r in lineage], text_columns=(2,)))
        body.append("</details>")
        body.append("<details><summary>Genome (benthic genome file, for <code>benthic "
                    "simulate</code>)</summary><pre>" + e(json.dumps(b["genome"], indent=1)) +
                    "</pre></details>")

    body.append("<h2>Experiments and their jobs</h2>")
    for x in m["experiments"]:
        body.append(f"<details><summary>{e(x['name'])}: {e(x['directory'])} ({x['runs']} runs)"
                    f"</summary><pre>{e(x['job_toml'])}</pre></details>")
    body.append("<details><summary>The comparison as <code>benthic compare</code> prints it"
                f"</summary><pre>{e(m['report_markdown'])}</pre></details>")

    page = ("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
            f"<title>{e(m['title'])}</title><style>{STYLE}</style>"
            f"<script>{SCRIPT}</script></head>\n<body>\n" + "\n".join(body) +
            "\n</body></html>\n")
    with open(args.out, "w") as f:
        f.write(page)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
