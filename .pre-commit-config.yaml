# pre-commit hooks: the same checks as .ci/run, with the tools of the
# project's environment (scripts/dev.sh setup installs them; nothing is
# downloaded). Install with: .venv/bin/pip install pre-commit && .venv/bin/pre-commit install
repos:
  - repo: local
    hooks:
      - id: ruff-check
        name: ruff check
        entry: .venv/bin/ruff check
        language: system
        types: [python]
      - id: ruff-format
        name: ruff format --check
        entry: .venv/bin/ruff format --check
        language: system
        types: [python]
      - id: clang-format
        name: clang-format --dry-run -Werror
        entry: clang-format --dry-run -Werror
        language: system
        types_or: [c++]
      - id: stubs
        name: _core.pyi against the module (mypy stubtest)
        entry: .venv/bin/python -m pytest -q tests/python/test_stubs.py
        language: system
        pass_filenames: false
        files: ^(python/missionplan/_core\.pyi|cpp/bindings/)
