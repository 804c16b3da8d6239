# The documentation site. Build it with `symgeom docs build` (mkdocs build --strict; the docs extra:
# pip install -e ".[docs]"). The navigation, the API pages and the executed notebooks come from the
# hooks in symgeom/doctools/hooks.py (see symgeom/doctools/site.py): nothing below lists a page.
site_name: symgeom
site_description: Machine-checked geometry and mechanics of filaments and membranes in viscous fluid (after Powers, Rev. Mod. Phys. 82, 1607 (2010))
docs_dir: docs
site_dir: site
strict: true
use_directory_urls: true

validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn
  not_found: warn

theme:
  name: material
  font: false             # system fonts: the site loads nothing from outside
  features:
    - navigation.sections
    - navigation.top
    - navigation.footer
    - search.highlight
    - content.code.copy
  palette:
    scheme: default
    primary: indigo

hooks:
  - symgeom/doctools/hooks.py

extra_javascript:
  - assets/mathjax-config.js
  - assets/mathjax/tex-chtml-full.js

extra_css:
  - assets/site.css

markdown_extensions:
  - toc:
      permalink: true
      slugify: !!python/object/apply:pymdownx.slugs.slugify
        kwds:
          case: lower
  - tables
  - attr_list
  - md_in_html
  - footnotes
  - admonition
  - pymdownx.details
  - pymdownx.superfences
  - pymdownx.highlight:
      use_pygments: true
  - pymdownx.inlinehilite
  - pymdownx.arithmatex:
      generic: true

plugins:
  - search
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [.]
          options:
            docstring_style: numpy
            docstring_section_style: table
            extensions:
              - symgeom.doctools.docstrings.RstDocstrings
            filters: ["!^_"]
            members_order: source
            show_source: false
            show_if_no_docstring: true
            show_root_heading: true
            show_root_full_path: true
            show_root_toc_entry: false
            show_symbol_type_heading: true
            show_symbol_type_toc: true
            show_signature_annotations: true
            separate_signature: true
            signature_crossrefs: false
            merge_init_into_class: true
            heading_level: 1
            show_submodules: false
  - mkdocs-jupyter:
      include: ["*.ipynb"]
      execute: false
      allow_errors: false
      include_source: false
      cache: false
