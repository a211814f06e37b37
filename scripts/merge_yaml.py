#!/usr/bin/env python3
"""Prints the YAML files given, merged in order (mappings key by key, a later value replacing an earlier one):
the run's and the per-training overrides files of scripts/run.sh. Run it with Debian's /usr/bin/python3 (PyYAML)."""
import sys

import yaml


def merge(base, over):
    if over is None:  # an empty value keeps the earlier one, as the C++ loaders' merge (mergeYaml) does
        return base
    if isinstance(base, dict) and isinstance(over, dict):
        merged = dict(base)
        for key, value in over.items():
            merged[key] = merge(base.get(key), value) if key in base else value
        return merged
    return over


def main():
    merged = {}
    for path in sys.argv[1:]:
        try:
            with open(path) as f:
                document = yaml.safe_load(f)
        except (OSError, yaml.YAMLError) as e:
            sys.exit(f"merge_yaml.py: {path}: {e}")
        if document is None:
            continue
        if not isinstance(document, dict):
            sys.exit(f"merge_yaml.py: {path}: expected a mapping of run sections at the top level")
        merged = merge(merged, document)
    yaml.safe_dump(merged, sys.stdout, default_flow_style=False, sort_keys=False)


if __name__ == "__main__":
    main()
