# Local hooks only: nothing is fetched (CI runs `pre-commit run --all-files` with the tools of the
# docs and test extras on PATH, from .venv/bin). Install the git hook with `pre-commit install`.
repos:
  - repo: local
    hooks:
      - id: ruff
        name: ruff check (pyproject.toml [tool.ruff])
        entry: ruff check --force-exclude
        language: system
        types: [python]
      - id: merge-conflict-markers
        name: no merge-conflict markers
        entry: '^(<<<<<<< |>>>>>>> )'
        language: pygrep
        types: [text]
      - id: import-layers
        name: import layers (lint-imports, pyproject.toml [tool.importlinter])
        entry: lint-imports
        language: system
        pass_filenames: false
        types: [python]
      - id: docs-check
        name: docs links, quoted commands and paths (symgeom docs check)
        entry: symgeom docs check
        language: system
        pass_filenames: false
        files: '\.(md|py)$'
