"""A small HTML page builder for the reproduce report: sections, tables and figures, no templates."""

import html
import os
import shutil

STYLE = """
body { font-family: sans-serif; max-width: 1100px; margin: 2em auto; color: #222; line-height: 1.4; }
h1 { border-bottom: 2px solid #345; } h2 { border-bottom: 1px solid #aab; margin-top: 2em; }
table { border-collapse: collapse; margin: 0.8em 0; font-size: 0.92em; }
th, td { border: 1px solid #ccd; padding: 0.25em 0.6em; text-align: right; }
th { background: #eef; } td:first-child, th:first-child { text-align: left; }
.pass { color: #070; font-weight: bold; } .fail { color: #b00; font-weight: bold; }
.note { color: #555; font-size: 0.9em; } figure { margin: 1em 0; }
figure img { max-width: 100%; border: 1px solid #ddd; } figcaption { color: #444; font-size: 0.9em; }
.oracle { background: #fff3d6; } code { background: #f4f4f8; padding: 0 0.2em; }
"""


class Page:
    def __init__(self, title, out_dir):
        self.title = title
        self.out_dir = out_dir
        self.parts = []
        os.makedirs(os.path.join(out_dir, "figures"), exist_ok=True)

    def heading(self, text, level=2):
        self.parts.append(f"<h{level}>{html.escape(text)}</h{level}>")

    def paragraph(self, text, cls=None):
        attr = f' class="{cls}"' if cls else ""
        self.parts.append(f"<p{attr}>{text}</p>")

    def table(self, header, rows, row_classes=None):
        out = ["<table><tr>" + "".join(f"<th>{html.escape(str(h))}</th>" for h in header) + "</tr>"]
        for i, row in enumerate(rows):
            cls = row_classes[i] if row_classes and row_classes[i] else None
            attr = f' class="{cls}"' if cls else ""
            out.append(f"<tr{attr}>" + "".join(f"<td>{cell}</td>" for cell in row) + "</tr>")
        out.append("</table>")
        self.parts.append("\n".join(out))

    def figure(self, path, caption):
        """Copies an image next to the report and shows it; says so when it is missing."""
        if not path or not os.path.exists(path):
            self.paragraph(f"(figure missing: {html.escape(str(path))})", "fail")
            return
        figures = os.path.join(self.out_dir, "figures")
        if os.path.dirname(os.path.abspath(path)) == os.path.abspath(figures):
            name = os.path.basename(path)  # drawn for the report
        else:
            name = os.path.basename(os.path.dirname(path)) + "_" + os.path.basename(path)
            shutil.copyfile(path, os.path.join(figures, name))
        self.parts.append(f'<figure><img src="figures/{html.escape(name)}" alt="{html.escape(caption)}">'
                          f"<figcaption>{caption}</figcaption></figure>")

    def write(self):
        path = os.path.join(self.out_dir, "index.html")
        with open(path, "w") as f:
            f.write(f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{html.escape(self.title)}</title>"
                    f"<style>{STYLE}</style></head><body><h1>{html.escape(self.title)}</h1>\n")
            f.write("\n".join(self.parts))
            f.write("\n</body></html>\n")
        return path


def verdict(ok):
    return '<span class="pass">holds</span>' if ok else '<span class="fail">misses</span>'


def fmt(value, digits=2, unit=""):
    if value is None:
        return "&ndash;"
    if isinstance(value, (int, float)):
        return f"{value:.{digits}f}{unit}"
    return html.escape(str(value))
