// MathJax 3 (served by the site from assets/mathjax/, see symgeom/doctools/site.py): the maths of
// the Markdown pages (pymdownx.arithmatex writes \( \) and \[ \] inside .arithmatex), of the
// docstrings (.. math:: becomes $$ ... $$) and of the notebooks' LaTeX outputs ($ ... $).
window.MathJax = {
  tex: {
    inlineMath: [["\\(", "\\)"], ["$", "$"]],
    displayMath: [["\\[", "\\]"], ["$$", "$$"]],
    processEscapes: true,
    processEnvironments: true,
    tags: "ams",
    // as in Jupyter: \text{g_12} is plain text (the textmacros package would reject its _ and ^)
    packages: {"[-]": ["textmacros"]}
  },
  options: {
    ignoreHtmlClass: ".*|",
    processHtmlClass: "arithmatex|jp-RenderedLatex|jp-RenderedMarkdown|jp-RenderedHTMLCommon|doc-contents"
  },
  startup: {
    pageReady: function () {
      return MathJax.startup.defaultPageReady().then(function () {
        document.body.setAttribute("data-mathjax", "typeset");
      });
    }
  }
};
