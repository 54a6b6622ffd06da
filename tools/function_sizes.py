#!/usr/bin/env python3
"""Lists the longest function bodies in C++ sources (a brace-matching heuristic, no parser).

usage: tools/function_sizes.py [--min N] [PATH ...]   (default: src include, N = 80)
A function is a top-level or namespace-level '{' block whose opening line looks like a
signature (contains '(' and is not a class, struct, namespace, enum or initializer).
"""
import os, re, sys

def strip(text):
    text = re.sub(r'//[^\n]*', '', text)
    text = re.sub(r'/\*.*?\*/', lambda m: '\n' * m.group(0).count('\n'), text, flags=re.S)
    text = re.sub(r'"(\\.|[^"\\\n])*"', '""', text)
    text = re.sub(r"'(\\.|[^'\\\n])*'", "''", text)
    return text

def functions(path):
    text = strip(open(path, encoding='utf-8', errors='replace').read())
    lines = text.split('\n')
    depth_kind = []  # stack of 'scope' or 'func' or 'block'
    result = []
    start = None
    head = ''
    for number, line in enumerate(lines, 1):
        for i, ch in enumerate(line):
            if ch == '{':
                inside_func = 'func' in depth_kind
                prefix = (head + ' ' + line[:i]).strip()
                kind = 'block'
                if not inside_func:
                    if re.search(r'\b(namespace|class|struct|enum|union)\b[^()]*$', prefix) or prefix.endswith('=') or prefix == '':
                        kind = 'scope'
                    elif ')' in prefix:
                        kind = 'func'
                        start = number
                        name = re.findall(r'([~\w:]+)\s*\(', prefix)
                        fname = name[0] if name else '?'
                depth_kind.append(kind)
                head = ''
            elif ch == '}':
                kind = depth_kind.pop() if depth_kind else 'scope'
                if kind == 'func' and 'func' not in depth_kind:
                    result.append((number - start + 1, path, start, fname))
                head = ''
            elif ch == ';' and 'func' not in depth_kind:
                head = ''
        if 'func' not in depth_kind:
            head = (head + ' ' + line)[-400:]
    return result

def main(argv):
    minimum = 80
    paths = []
    it = iter(argv)
    for a in it:
        if a == '--min':
            minimum = int(next(it))
        else:
            paths.append(a)
    paths = paths or ['src', 'include']
    found = []
    for p in paths:
        for root, _, files in os.walk(p):
            for f in files:
                if f.endswith(('.cpp', '.h')):
                    found += functions(os.path.join(root, f))
    found.sort(reverse=True)
    print(f'{sum(1 for x in found if x[0] > minimum)} functions over {minimum} lines')
    for size, path, line, name in found:
        if size <= minimum:
            break
        print(f'{size:5d}  {path}:{line}  {name}')

if __name__ == '__main__':
    main(sys.argv[1:])
