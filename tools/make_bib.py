"""Write book/references.bib from the paper's thebibliography (run once; output is committed).

Usage: python tools/make_bib.py PAPER.tex > book/references.bib
"""

import re
import sys


def authors(text):
    text = text.replace("et~al.", "and others").replace("et al.", "and others").strip().rstrip(".")
    out = []
    for a in [x.strip() for x in text.split(",")]:
        if a == "and others":
            out.append("others")
            continue
        m = re.match(r"^(.*?)\s+([A-Z]{1,4})$", a)
        if m:
            last, ini = m.groups()
            out.append(f"{last}, {' '.join(c + '.' for c in ini)}")
        elif a:
            out.append("{" + a + "}")
    return " and ".join(out)


def main(path):
    src = open(path, encoding="utf-8").read()
    body = src.split(r"\begin{thebibliography}")[1].split(r"\end{thebibliography}")[0]
    items = re.split(r"\\bibitem\{([^}]+)\}", body)[1:]
    print("% The paper's bibliography, converted by tools/make_bib.py. The paper itself and\n"
          "% this companion come first.\n")
    print("""@misc{Vincent2020,
  author = {Vincent, L. and Zheng, M. and Costello, J. H. and Kanso, E.},
  title = {Enhanced flight performance in non-uniformly flexible wings},
  note = {The paper this book reproduces (LaTeX source with supplementary appendix; year from its bibliography file name, Vincent2020)},
  year = {2020}
}

@misc{flexwing,
  author = {{The flexwing developers}},
  title = {flexwing: an executable companion to ``Enhanced flight performance in non-uniformly flexible wings''},
  year = {2026},
  note = {version 0.1.0}
}
""")
    for key, block in zip(items[::2], items[1::2], strict=True):
        parts = [p.strip().replace("\n", " ") for p in block.split(r"\newblock")]
        parts = [re.sub(r"\s+", " ", p) for p in parts]
        auth = authors(parts[0]) if parts else ""
        title = parts[1].rstrip(".") if len(parts) > 1 else ""
        venue = " ".join(parts[2:]).strip()
        venue = re.sub(r"\\url\{([^}]*)\}", r"\\url{\1}", venue)
        year = re.search(r"(19|20)\d\d", venue)
        fields = [f"  author = {{{auth}}}", f"  title = {{{{{title}}}}}",
                  f"  howpublished = {{{venue.rstrip('.')}}}"]
        if year:
            fields.append(f"  year = {{{year.group(0)}}}")
        print(f"@misc{{{key},\n" + ",\n".join(fields) + "\n}\n")


if __name__ == "__main__":
    main(sys.argv[1])
