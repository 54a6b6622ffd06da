#!/usr/bin/env python3
"""Prints, per layer folder, which other layers' headers it includes (from the #include lines).

usage: tools/include_graph.py [--files] [ROOT]        (ROOT: the repository, default: the parent of tools/)

A layer is a folder of src/ together with include/ReSy/<folder>/; top-level files of src/ and
include/ReSy/ form the layer "(top)". Includes are attributed by their text: <ReSy/X/...> is the
public header of layer X, "X/..." the private header of layer X beside its sources (src/ is a
private include directory of every layer). Each edge says how many #include lines it has, from
public headers (pub) and from sources or private headers (src), and whether the include goes to a
private header. The last column checks the edge against the libraries: (top), internal and surface
make resy_core, which every layer links; any other dependency must be listed in
the DEPENDS of `resy_layer(<layer> ...)` in src/CMakeLists.txt, and a public header must not include a
private one. Exit status 1 when some edge is not backed (so CI can run it).
"""
import os, re, sys
from collections import defaultdict

CORE = {'(top)', 'internal', 'surface'}
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')


def layer_of_include(kind, target, private_layers):
    parts = target.split('/')
    if kind == '<':
        if parts[0] != 'ReSy':
            return None, False
        return (parts[1] if len(parts) > 2 else '(top)'), False
    if len(parts) >= 2 and parts[0] in private_layers:
        return parts[0], True
    return None, False  # a header beside the file (tests' support) or an external one


def declared_dependencies(root):
    """the resy_<layer> targets each `resy_layer(<layer> ... DEPENDS ...)` of src/CMakeLists.txt links"""
    deps = defaultdict(set)
    path = os.path.join(root, 'src', 'CMakeLists.txt')
    text = re.sub(r'#.*', '', open(path).read())
    for m in re.finditer(r'^\s*resy_layer\(\s*(\w+)([^)]*)\)', text, re.M):
        words = m.group(2).split()
        if 'DEPENDS' in words:
            linked = words[words.index('DEPENDS') + 1:]
            deps[m.group(1)] = {d[len('resy_'):] for d in linked if d.startswith('resy_')}
    return deps


def closure(layer, deps):
    seen, todo = set(), [layer]
    while todo:
        for d in deps.get(todo.pop(), ()):
            if d not in seen:
                seen.add(d)
                todo.append(d)
    return seen


def main(argv):
    show_files = '--files' in argv
    args = [a for a in argv if a != '--files']
    root = args[0] if args else os.path.join(os.path.dirname(os.path.abspath(__file__)), '..')
    src, inc = os.path.join(root, 'src'), os.path.join(root, 'include', 'ReSy')
    private_layers = {d for d in os.listdir(src) if os.path.isdir(os.path.join(src, d))}
    edges = defaultdict(lambda: {'pub': 0, 'src': 0, 'private': 0, 'files': set()})
    layers = set()
    for base, public in ((src, False), (inc, True)):
        for folder, _, files in os.walk(base):
            relative = os.path.relpath(folder, base)
            layer = '(top)' if relative == '.' else relative.split(os.sep)[0]
            for name in files:
                if not name.endswith(('.h', '.hpp', '.cpp')):
                    continue
                layers.add(layer)
                path = os.path.join(folder, name)
                for line in open(path, encoding='utf-8', errors='replace'):
                    m = INCLUDE.match(line)
                    if not m:
                        continue
                    target, private = layer_of_include(m.group(1), m.group(2), private_layers)
                    if target is None or target == layer:
                        continue
                    e = edges[(layer, target)]
                    e['pub' if public else 'src'] += 1
                    e['private'] += 1 if private else 0
                    if private and public:
                        e['public_includes_private'] = True
                    e['files'].add(os.path.relpath(path, root) + ' -> ' + m.group(2))
    deps = declared_dependencies(root)
    bad = 0
    for layer in sorted(layers):
        out = sorted((t, e) for (l, t), e in edges.items() if l == layer)
        library = 'resy_core' if layer in CORE else 'resy_' + layer
        linked = closure(layer, deps)
        print(f'{layer}  [{library}' + (f' + {", ".join(sorted("resy_" + d for d in linked))}' if linked else '') + ']')
        if not out:
            print('    (no other layer)')
        for target, e in out:
            backed = target in CORE or (layer not in CORE and target in linked)
            notes = []
            if not backed:
                notes.append('NOT LINKED')
            if e.get('public_includes_private'):
                notes.append('PUBLIC HEADER INCLUDES PRIVATE')
            bad += 1 if notes else 0
            what = f"pub {e['pub']}, src {e['src']}" + (f", private headers {e['private']}" if e['private'] else '')
            print(f'    -> {target:10s} {what}' + ('   ' + ', '.join(notes) if notes else ''))
            if show_files:
                for f in sorted(e['files']):
                    print('         ' + f)
    return 1 if bad else 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
