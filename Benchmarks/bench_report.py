"""The benchmark's report: results.md and trade.png from results.json
(bench.py writes them after a run; `bench.py --replot` rewrites them)."""
import json
import os


def isosurface_markdown(results):
    iso = results["isosurface"]
    lines = ["## Isosurface in the volume: bluntfin, density %g, opacity %g (%d tetrahedra, %dx%d; "
             "exact reference %.1f s; vtkContourFilter %.2f s, %d triangles)" % (
                 iso["value"], iso["opacity"], iso["tets"], iso["size"][0], iso["size"][1],
                 iso["exact_seconds"], iso["contour_seconds"], iso["contour_triangles"]), "",
             "Machine: %s, %s; date %s. Errors against the exact reference drawing the same (the surface "
             "in the volume, lit, or alone), RGB of the 8-bit window image over black; ours also in float "
             "(RGBA; ties left out: pixels whose ray passes within 1/128 pixel of a cell's footprint edge, "
             "or of a curve where the isosurface meets a cell face, where float and double may disagree "
             "on a cell or a crossing).%s" % (
                 results["machine"]["cpu"], results["machine"]["gl_renderer"],
                 results.get("isosurface_date", results["date"]),
                 " Load average during the run %.1f: compare frame times within this table only." %
                 iso["load_average"] if "load_average" in iso else ""), "",
             "| renderer | first (s) | median (s) | max error | RMS error | > 1/255 | our float max | ties (at surface edges) | pieces / cells |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r in iso["renderers"]:
        e, f = r.get("error_8bit_rgb"), r.get("error_float_rgba")
        lines.append("| %s | %.3f | %.3f | %s | %s | %s | %s | %s | %s |" % (
            r["renderer"], r["first_frame_s"], r["median_frame_s"],
            "%.4f" % e["max"] if e else "-", "%.5f" % e["rms"] if e else "-",
            "%.1f%%" % (100 * e["over_1_255"]) if e else "-",
            "%.2e" % f["max"] if f else "-", "%d (%d)" % (f["ties"], f["surface_ties"]) if f else "-",
            "%d / %d" % (r["pieces"], r["cells"]) if "pieces" in r else "-"))
    return "\n".join(lines) + "\n"


def trade_plot(results, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(10, 6.5))
    names = []
    for scene in results["scenes"]:
        for r in scene["renderers"]:
            if r["renderer"] not in names:
                names.append(r["renderer"])
    cmap = plt.get_cmap("tab20")
    style = {n: ("o^sv<>pPXD*hH+x"[i % 15], cmap(i % 20)) for i, n in enumerate(names)}
    for scene in results["scenes"]:
        if scene["tets"] < 1000:
            continue  # single tetrahedra: no timing worth plotting
        for r in scene["renderers"]:
            name = r["renderer"]
            marker, color = style[name]
            ax.scatter(r["median_frame_s"], max(r["error_8bit_rgb"]["rms"], 1e-6), marker=marker, color=color,
                       s=40, label=name if name not in ax.get_legend_handles_labels()[1] else None)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("median frame time (s)")
    ax.set_ylabel("RMS error against the exact integral (8-bit RGB)")
    ax.set_title("Speed/accuracy trade: one point per renderer and mesh scene (%s)" % results["machine"]["gl_renderer"])
    ax.legend(fontsize=7, loc="best")
    fig.tight_layout()
    fig.savefig(path, dpi=100)


def markdown(results):
    lines = ["# Benchmark results", "",
             "Machine: %s, %s; date %s. Frame times: median of %d frames after a first frame." % (
                 results["machine"]["cpu"], results["machine"]["gl_renderer"], results["date"], results["frames"]),
             "Errors against the exact CPU integral, RGB of the 8-bit window image over black (0..1).", ""]
    for scene in results["scenes"]:
        lines += ["## %s (%d tetrahedra, %dx%d; exact reference %.1f s)" % (
            scene["name"], scene["tets"], scene["size"][0], scene["size"][1], scene["exact_seconds"]), ""]
        if scene.get("date"):  # rerun alone (bench.py --scenes)
            lines += ["Measured %s by `bench.py --scenes %s` (median of %d frames; load average %.1f), "
                      "not in the run above: compare frame times within this table only." % (
                          scene["date"], scene["name"], scene.get("frames", results["frames"]),
                          scene.get("load_average", float("nan"))), ""]
        lines += [
            "| renderer | first (s) | median (s) | max error | RMS error | > 1/255 | our float max | "
            "px > 1/1024 | worst pixel (x, y): what | float max away from footprint edges | GPU MiB |",
            "|---|---|---|---|---|---|---|---|---|---|---|"]
        for r in scene["renderers"]:
            e = r["error_8bit_rgb"]
            f = r.get("error_float_rgba", {})
            fl = "%.5f" % f["max"] if f else "-"
            over = str(f["pixels_over_1_1024"]) if "pixels_over_1_1024" in f else "-"
            worst = "(%d, %d): %s" % (f["worst_pixel"]["x"], f["worst_pixel"]["y"], f["worst_pixel"]["kind"]) \
                if "worst_pixel" in f else "-"
            untied = "%.5f" % f["max_without_ties"] if "max_without_ties" in f else "-"
            mem = "%.1f" % (r["gpu_bytes"] / 2 ** 20) if "gpu_bytes" in r else "-"
            lines.append("| %s | %.3f | %.3f | %.4f | %.5f | %.1f%% | %s | %s | %s | %s | %s |" % (
                r["renderer"], r["first_frame_s"], r["median_frame_s"], e["max"], e["rms"],
                100 * e["over_1_255"], fl, over, worst, untied, mem))
        lines.append("")
    if results.get("scaling"):
        lines += ["## Frame time against the number of tetrahedra (wavelet, 1024x768)", "",
                  "Tiny view: the same mesh a few pixels wide (what each cell costs before fragments).", ""]
        if results.get("scaling_date"):
            lines += ["Measured %s." % results["scaling_date"], ""]
        lines += [
                  "| tetrahedra | renderer | median (s) | tetrahedra/s | ratio to VTK PT | tiny view (s) | pieces | CPU B/tet | GPU B/tet |",
                  "|---|---|---|---|---|---|---|---|---|"]
        vtk_t = {r["tets"]: r["median_frame_s"] for r in results["scaling"]["tets"] if r["renderer"] == "VTK projected tetrahedra"}
        for r in results["scaling"]["tets"]:
            opt = lambda k, f: (f % r[k]) if k in r else "-"
            lines.append("| %d | %s | %.3f | %.3g | %.2f | %s | %s | %s | %s |" % (
                r["tets"], r["renderer"], r["median_frame_s"], r["tets_per_second"], r["median_frame_s"] / vtk_t[r["tets"]],
                opt("tiny_view_frame_s", "%.3f"), opt("pieces", "%d"), opt("cpu_bytes_per_tet", "%.0f"), opt("gpu_bytes_per_tet", "%.0f")))
        lines += ["", "## Where the frame goes (ours, ProfileFrames: the GPU is waited for after each phase)", "",
                  "| tetrahedra | renderer | prepare (ms) | sort (ms) | pieces + upload (ms) | draw (ms) | composite (ms) |",
                  "|---|---|---|---|---|---|---|"]
        for r in results["scaling"]["tets"]:
            if "profile_s" in r:
                p = r["profile_s"]
                lines.append("| %d | %s | %.1f | %.1f | %.1f | %.1f | %.1f |" % (
                    r["tets"], r["renderer"], 1e3 * p["prepare"], 1e3 * p["sort"], 1e3 * p["pieces"], 1e3 * p["draw"], 1e3 * p["composite"]))
        image_tets = results["scaling"]["image"][0]["tets"] if results["scaling"]["image"] else 0
        lines += ["", "## Frame time against image size (wavelet, %d tetrahedra)" % image_tets, "",
                  "Ours: where the frame goes (ProfileFrames), the CPU's phases (prepare, sort, pieces and "
                  "their upload) apart from the draw.", "",
                  "| size | renderer | median (s) | ratio to VTK PT | CPU phases (ms) | draw (ms) | composite (ms) |",
                  "|---|---|---|---|---|---|---|"]
        vtk_i = {tuple(r["size"]): r["median_frame_s"] for r in results["scaling"]["image"]
                 if r["renderer"] == "VTK projected tetrahedra"}
        for r in results["scaling"]["image"]:
            p = r.get("profile_s")
            cpu = "%.1f" % (1e3 * (p["prepare"] + p["sort"] + p["pieces"])) if p else "-"
            ratio = "%.2f" % (r["median_frame_s"] / vtk_i[tuple(r["size"])]) if tuple(r["size"]) in vtk_i else "-"
            lines.append("| %dx%d | %s | %.3f | %s | %s | %s | %s |" % (
                r["size"][0], r["size"][1], r["renderer"], r["median_frame_s"], ratio, cpu,
                "%.1f" % (1e3 * p["draw"]) if p else "-", "%.1f" % (1e3 * p["composite"]) if p else "-"))
    if results.get("isosurface"):
        lines += [""] + isosurface_markdown(results).rstrip("\n").split("\n")
    if results.get("colormap"):
        lines += colormap_markdown(results["colormap"])
    return "\n".join(lines) + "\n"


def colormap_markdown(rows):
    """The colour-map series' table: per map, ours beside VTK's projected tetrahedra."""
    lines = ["", "## Colour maps as ParaView's presets have them (wavelet, 1024x768)", "",
             "Errors against the exact integral of the continuous function (8-bit RGB, max); "
             "pieces: what ours draws (cells once per interval of the nodes where the function "
             "bends).", "",
             "| map | colour nodes | ours median (s) | VTK PT median (s) | ratio | pieces (per cell) "
             "| ours max error | VTK PT max error |", "|---|---|---|---|---|---|---|---|"]
    by = {}
    for r in rows:
        by.setdefault((r.get("map", "smooth RGB"), r["colour_nodes"]), {})[r["renderer"]] = r
    for (label, nodes), pair in by.items():
        o, v = pair.get("ours partial pre-integration"), pair.get("VTK projected tetrahedra")
        if not (o and v):
            continue
        per_cell = ("%d (%.2f)" % (o["pieces"], o["pieces"] / o["cells"])) if "cells" in o \
            else "%d" % o.get("pieces", 0)
        lines.append("| %s | %d | %.3f | %.3f | %.2f | %s | %.4f | %.4f |" % (
            label, nodes, o["median_frame_s"], v["median_frame_s"],
            o["median_frame_s"] / v["median_frame_s"], per_cell, o["error_8bit_rgb"]["max"],
            v["error_8bit_rgb"]["max"]))
    return lines


def replot(out):
    """Rewrite results.md and trade.png from an existing results.json."""
    with open(os.path.join(out, "results.json")) as f:
        results = json.load(f)
    with open(os.path.join(out, "results.md"), "w") as f:
        f.write(markdown(results))
    trade_plot(results, os.path.join(out, "trade.png"))
