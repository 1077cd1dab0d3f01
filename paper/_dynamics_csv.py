"""Shared CSV reader of the plot scripts: '# key = value' header lines and one column line."""
import csv


def read(path):
    """Returns (params: dict, rows: list of dicts) of a fog CSV file."""
    params, lines = {}, []
    with open(path) as f:
        for line in f:
            if line.startswith('#'):
                body = line[1:].strip()
                if ' = ' in body:
                    k, v = body.split(' = ', 1)
                    params[k.strip()] = v.strip()
            else:
                lines.append(line)
    rows = list(csv.DictReader(lines))
    return params, rows


def num(s):
    return float(s) if s not in ('', None) else float('nan')


def runs(xs, flags):
    """Maximal runs [x_from, x_to] of consecutive True flags along sorted xs."""
    out, start, prev = [], None, None
    for x, f in zip(xs, flags):
        if f and start is None:
            start = x
        if not f and start is not None:
            out.append((start, prev))
            start = None
        prev = x
    if start is not None:
        out.append((start, prev))
    return out
