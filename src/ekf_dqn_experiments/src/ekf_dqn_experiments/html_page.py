"""index.html of a run report: one static page, no script, no server, no network; images by
relative path, so the report folder can be copied or opened from anywhere."""

import html
import math
import os

STYLE = """
body { font-family: sans-serif; margin: 1.5em auto; max-width: 62em; color: #222; }
h1 { font-size: 1.5em; } h2 { font-size: 1.2em; margin-top: 2em; border-bottom: 1px solid #ccc; }
table { border-collapse: collapse; margin: 0.6em 0; font-size: 0.9em; }
th, td { border: 1px solid #bbb; padding: 0.2em 0.5em; text-align: right; }
th { background: #eee; } td.text { text-align: left; }
tr.drawn td { background: #fff5e6; }
img { max-width: 100%; border: 1px solid #ddd; margin: 0.4em 0; }
.notes li { color: #8a4b00; }
"""


def esc(value):
    return html.escape(str(value), quote=True)


def number(value, form='%.3f'):
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return 'n/a'
    return form % value


def termination(row):
    """The episode's end from episodes.csv's flags (the same words as MissionStatus)."""
    for column, word in (('success', 'success'), ('hit_person', 'person'),
                         ('collision', 'collision'), ('timeout', 'timeout')):
        if int(float(row[column])):
            return word
    return 'unfinished'


def _table(header, rows, classes=None):
    head = ''.join('<th>%s</th>' % esc(h) for h in header)
    body = []
    for i, row in enumerate(rows):
        cls = ' class="%s"' % classes[i] if classes and classes[i] else ''
        cells = ''.join('<td class="text">%s</td>' % c[1] if isinstance(c, tuple)
                        else '<td>%s</td>' % esc(c) for c in row)
        body.append('<tr%s>%s</tr>' % (cls, cells))
    return '<table><tr>%s</tr>\n%s\n</table>' % (head, '\n'.join(body))


def _figure(name, alt):
    return '<p><img src="%s" alt="%s"></p>' % (esc(name), esc(alt))


def episode_rows(rows, drawn):
    """The episode table: one row of episodes.csv per episode, numbers as the CSV has them
    (the return rounded to 3 decimals)."""
    table = []
    for r in rows:
        episode = int(r['episode'])
        link = ('<a href="#episode-%d">drawn below</a>' % episode) if episode in drawn else ''
        table.append([episode, int(r['steps']), '%.3f' % float(r['return']),
                      'yes' if int(float(r['success'])) else 'no', int(r['targets_reached']),
                      termination(r), int(r['safety_braked_ticks']), ('', link)])
    return table


def write_index(path, report):
    """report: the dict built by bag_report.build_report (see there)."""
    rows = report['rows']
    drawn = [e['episode'] for e in report['episodes']]
    run = report['run']
    parts = ['<!DOCTYPE html>\n<html lang="en">\n<head>\n<meta charset="utf-8">\n'
             '<title>Run report: %s</title>\n<style>%s</style>\n</head>\n<body>'
             % (esc(run['name']), STYLE),
             '<h1>Run report: %s</h1>' % esc(run['name']),
             _table(['what', 'value'], [[('', esc(k)), ('', esc(v))] for k, v in run['facts']])]
    if report['notes']:
        parts.append('<h2 id="notes">What this report could not show</h2>\n<ul class="notes">%s'
                     '</ul>' % ''.join('<li>%s</li>' % esc(n) for n in report['notes']))
    totals = report['totals']
    parts += ['<h2 id="scores">Score curve</h2>',
              '<p>%d episodes in episodes.csv, %d successes (%s %%), mean return %s, best %s.</p>'
              % (totals['episodes'], totals['successes'],
                 number(totals['success_rate_percent'], '%.1f'),
                 number(totals['mean_return']), number(totals['best_return'])),
              _figure(report['score_figure'], 'score per episode')]
    parts += ['<h2 id="episodes">Episodes</h2>',
              '<p>From episodes.csv; the rows drawn below are highlighted.</p>',
              _table(['episode', 'steps', 'return', 'success', 'targets', 'termination',
                      'braked ticks', ''], episode_rows(rows, drawn),
                     ['drawn' if int(r['episode']) in drawn else '' for r in rows])]
    for episode in report['episodes']:
        parts += _episode_section(episode)
    parts.append('</body>\n</html>\n')
    tmp = path + '.tmp'
    with open(tmp, 'w', encoding='utf-8') as stream:
        stream.write('\n'.join(parts))
    os.replace(tmp, path)


def _episode_section(episode):
    n = episode['episode']
    out = ['<h2 id="episode-%d">Episode %d (%s)</h2>' % (n, n, esc(episode['why']))]
    facts = [[('', esc(k)), ('', esc(v))] for k, v in episode['facts']]
    out.append(_table(['what', 'value'], facts))
    for name, alt in episode['figures']:
        out.append(_figure(name, alt))
    for note in episode['notes']:
        out.append('<p class="notes">%s</p>' % esc(note))
    return out
