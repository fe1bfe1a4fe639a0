#!/usr/bin/env python3
"""The one list of what the site's start page offers (docs/web.md): the lecture's steps
(examples/lecture/lecture.json), the challenges (examples/challenges/challenges.json) and the examples
(every examples/*.json but those two lists), each with its link and its thumbnail.

  start_list.py EXAMPLES_DIR --json OUT.json      the start page's data (site/start.json)
  start_list.py EXAMPLES_DIR --thumbnails         "PRESET_FILE THUMBNAIL" per line, for site.cmake
  start_list.py EXAMPLES_DIR --markdown [URL]     the list for docs/web.md, links under URL
                                                  (default http://127.0.0.1:8080/, what .ci/web.sh serves)
  start_list.py EXAMPLES_DIR --check-doc DOC.md   exit 1 when DOC.md's list (between the markers)
                                                  differs from --markdown's
  start_list.py EXAMPLES_DIR --update-doc DOC.md  writes --markdown's list between DOC.md's markers

Titles: a step's and a challenge's title is its preset's "name", as the explorer's Lecture and
Challenge windows show it, and the step's caption and the challenge's task are their descriptions. An
example goes by its preset name (its file's, as ?preset= takes it) with its "name" as the title.
Standard library only.
"""
import argparse
import json
import sys
from pathlib import Path

DEFAULT_SITE = 'http://127.0.0.1:8080/'
BEGIN_MARKER = '<!-- start-list: begin (app/web/start_list.py --markdown writes it) -->'
END_MARKER = '<!-- start-list: end -->'
LECTURE_INDEX = Path('lecture') / 'lecture.json'
CHALLENGE_INDEX = Path('challenges') / 'challenges.json'


class ListError(Exception):
    pass


def read_json(path):
    try:
        return json.loads(path.read_text(encoding='utf-8'))
    except (OSError, ValueError) as error:
        raise ListError(f'{path}: {error}') from error


def field(item, key, where):
    if not isinstance(item, dict) or not isinstance(item.get(key), str):
        raise ListError(f'{where}: "{key}" must be a string')
    return item[key]


def preset_name(examples, file):
    """The name ?preset= takes: the path under examples/ without .json."""
    return file.relative_to(examples).with_suffix('').as_posix()


def entry(examples, file, description):
    name = preset_name(examples, file)
    return {'preset': name, 'title': read_json(file).get('name', '') or name, 'description': description,
            'thumbnail': f'thumbnails/{name}.png'}


def start_list(examples):
    lecture = read_json(examples / LECTURE_INDEX)
    steps = []
    for number, step in enumerate(lecture.get('steps', []), start=1):
        where = f'{examples / LECTURE_INDEX}: steps[{number - 1}]'
        item = entry(examples, examples / LECTURE_INDEX.parent / field(step, 'file', where),
                     field(step, 'caption', where))
        item.update(number=number, href=f'?lecture={number}')
        steps.append(item)
    challenges = []
    for index, challenge in enumerate(read_json(examples / CHALLENGE_INDEX).get('challenges', [])):
        where = f'{examples / CHALLENGE_INDEX}: challenges[{index}]'
        file = examples / CHALLENGE_INDEX.parent / field(challenge, 'file', where)
        item = entry(examples, file, field(challenge, 'task', where))
        # The explorer's --challenge and the page's ?challenge= name a challenge by its file's stem.
        item.update(name=file.stem, href=f'?challenge={file.stem}')
        challenges.append(item)
    examples_list = []
    for file in sorted(examples.glob('*.json')):
        item = entry(examples, file, '')
        item['href'] = f'?preset={item["preset"]}'
        examples_list.append(item)
    if not steps or not challenges or not examples_list:
        raise ListError(f'{examples}: the lecture, the challenges and the examples must each hold one at least')
    return {'title': lecture.get('title', 'Lecture'), 'steps': steps, 'challenges': challenges,
            'examples': examples_list}


def markdown(data, site):
    site = site if site.endswith('/') else site + '/'
    link = lambda item: f'[{item["title"]}]({site}index.html{item["href"]})'
    lines = [f'**{data["title"]}**, step by step:', '']
    lines += [f'{s["number"]}. {link(s)}' for s in data['steps']]
    lines += ['', 'Challenges:', '']
    lines += [f'- {link(c)} (`{c["name"]}`): {c["description"]}' for c in data['challenges']]
    lines += ['', 'Examples:', '']
    lines += [f'- [{e["preset"]}]({site}index.html{e["href"]}): {e["title"]}' for e in data['examples']]
    return '\n'.join(lines) + '\n'


def split_doc(doc):
    """DOC's text before its list (through the first marker), the list, and the rest (from the second)."""
    text = doc.read_text(encoding='utf-8')
    begin, end = text.find(BEGIN_MARKER), text.find(END_MARKER)
    if begin < 0 or end < begin:
        raise ListError(f'{doc}: the markers "{BEGIN_MARKER}" and "{END_MARKER}" are missing')
    begin += len(BEGIN_MARKER)
    return text[:begin], text[begin:end].strip('\n') + '\n', text[end:]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('examples', type=Path)
    action = parser.add_mutually_exclusive_group(required=True)
    action.add_argument('--json', type=Path, metavar='OUT')
    action.add_argument('--thumbnails', action='store_true')
    action.add_argument('--markdown', nargs='?', const=DEFAULT_SITE, metavar='URL')
    action.add_argument('--check-doc', type=Path, metavar='DOC')
    action.add_argument('--update-doc', type=Path, metavar='DOC')
    args = parser.parse_args()
    try:
        data = start_list(args.examples)
        if args.json:
            args.json.write_text(json.dumps(data, ensure_ascii=False, indent=1) + '\n', encoding='utf-8')
        elif args.thumbnails:
            for item in data['steps'] + data['challenges'] + data['examples']:
                print(f'{item["preset"]}.json {item["thumbnail"]}')
        elif args.markdown:
            sys.stdout.write(markdown(data, args.markdown))
        elif args.update_doc:
            before, _, after = split_doc(args.update_doc)
            args.update_doc.write_text(before + '\n' + markdown(data, DEFAULT_SITE) + after, encoding='utf-8')
        elif split_doc(args.check_doc)[1] != markdown(data, DEFAULT_SITE):
            print(f'{args.check_doc}: the list of the lecture, the challenges and the examples is out of date; '
                  f'update it with\n  python3 app/web/start_list.py examples --update-doc {args.check_doc}',
                  file=sys.stderr)
            return 1
        else:
            print(f'{args.check_doc}: the list matches app/web/start_list.py --markdown')
    except ListError as error:
        print(f'start_list.py: {error}', file=sys.stderr)
        return 1
    return 0


if __name__ == '__main__':
    sys.exit(main())
