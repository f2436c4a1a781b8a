"""Opens a local HTML file in Debian's headless Chromium and reports what a reader would
see: every <img> and whether it decoded, console errors, uncaught exceptions, failed loads,
and a full-page screenshot.

Driven over the DevTools protocol (python3-websocket), so the page under test needs no
script of its own. The flags keep Chromium off the network: without the background-
networking ones it tries to reach Google's services and the closed network refuses them.
"""

import base64
import json
import os
import shutil
import subprocess
import tempfile
import time
import urllib.request

import websocket

FLAGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
         '--disable-background-networking', '--disable-component-update', '--disable-sync',
         '--hide-scrollbars', '--window-size=1200,900', '--remote-debugging-port=0']
# Upper bounds for a browser that hangs, so a broken Chromium fails the test instead of
# blocking make test; a healthy one answers in well under a second.
START_LIMIT_S = 60.0
LOAD_LIMIT_S = 60.0

IMAGES_JS = ('Array.from(document.images).map(function (i) { return {src: i.getAttribute("src"),'
             ' complete: i.complete, width: i.naturalWidth, height: i.naturalHeight}; })')


class PageReport:

    def __init__(self):
        self.images = []
        self.console_errors = []
        self.exceptions = []
        self.log_errors = []
        self.failed_loads = []

    def problems(self):
        broken = ['broken image %s' % i['src'] for i in self.images
                  if not i['complete'] or i['width'] <= 0 or i['height'] <= 0]
        return (broken + ['console error: %s' % e for e in self.console_errors]
                + ['exception: %s' % e for e in self.exceptions]
                + ['browser log error: %s' % e for e in self.log_errors]
                + ['failed load: %s' % e for e in self.failed_loads])


class _DevTools:

    def __init__(self, url):
        self.ws = websocket.create_connection(url, suppress_origin=True, timeout=LOAD_LIMIT_S)
        self.next_id = 0
        self.events = []

    def call(self, method, **params):
        self.next_id += 1
        self.ws.send(json.dumps({'id': self.next_id, 'method': method, 'params': params}))
        while True:
            message = json.loads(self.ws.recv())
            if message.get('id') == self.next_id:
                if 'error' in message:
                    raise RuntimeError('%s: %s' % (method, message['error']))
                return message.get('result', {})
            self.events.append(message)

    def wait_event(self, method):
        deadline = time.monotonic() + LOAD_LIMIT_S
        while not any(e.get('method') == method for e in self.events):
            if time.monotonic() > deadline:
                raise RuntimeError('Chromium sent no %s' % method)
            self.events.append(json.loads(self.ws.recv()))


def _port(profile, proc):
    marker = os.path.join(profile, 'DevToolsActivePort')
    deadline = time.monotonic() + START_LIMIT_S
    while time.monotonic() < deadline:
        if proc.poll() is not None:
            raise RuntimeError('chromium exited with code %d at start' % proc.returncode)
        if os.path.exists(marker):
            with open(marker) as stream:
                lines = stream.read().split()
            if lines:
                return int(lines[0])
        time.sleep(0.05)
    raise RuntimeError('chromium opened no DevTools port')


def _page_socket(port):
    # Straight to localhost: a proxy from the environment must not see this request.
    opener = urllib.request.build_opener(urllib.request.ProxyHandler({}))
    with opener.open('http://127.0.0.1:%d/json/list' % port, timeout=LOAD_LIMIT_S) as reply:
        targets = json.load(reply)
    return next(t['webSocketDebuggerUrl'] for t in targets if t.get('type') == 'page')


def inspect(html_path, screenshot_path, chromium='chromium'):
    """PageReport of `html_path`; writes the full-page screenshot to `screenshot_path`."""
    profile = tempfile.mkdtemp(prefix='report_chromium_')
    proc = subprocess.Popen([chromium] + FLAGS + ['--user-data-dir=' + profile, 'about:blank'],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        tools = _DevTools(_page_socket(_port(profile, proc)))
        for domain in ('Page', 'Runtime', 'Log', 'Network'):
            tools.call(domain + '.enable')
        tools.call('Page.navigate', url='file://' + os.path.abspath(html_path))
        tools.wait_event('Page.loadEventFired')
        report = PageReport()
        report.images = tools.call('Runtime.evaluate', expression=IMAGES_JS,
                                   returnByValue=True)['result']['value']
        size = tools.call('Page.getLayoutMetrics')['cssContentSize']
        shot = tools.call('Page.captureScreenshot', format='png', captureBeyondViewport=True,
                          clip={'x': 0, 'y': 0, 'width': size['width'],
                                'height': size['height'], 'scale': 1})
        with open(screenshot_path, 'wb') as stream:
            stream.write(base64.b64decode(shot['data']))
        _collect(tools.events, report)
        tools.ws.close()
        return report
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
        shutil.rmtree(profile, ignore_errors=True)


def _collect(events, report):
    for event in events:
        method, params = event.get('method'), event.get('params', {})
        if method == 'Runtime.consoleAPICalled' and params.get('type') in ('error', 'assert'):
            report.console_errors.append(' '.join(str(a.get('value', a.get('description')))
                                                  for a in params.get('args', [])))
        elif method == 'Runtime.exceptionThrown':
            details = params.get('exceptionDetails', {})
            report.exceptions.append(details.get('exception', {}).get('description')
                                     or details.get('text'))
        elif method == 'Log.entryAdded' and params.get('entry', {}).get('level') == 'error':
            entry = params['entry']
            report.log_errors.append('%s %s' % (entry.get('text'), entry.get('url', '')))
        elif method == 'Network.loadingFailed':
            report.failed_loads.append('%s (%s)' % (params.get('errorText'),
                                                    params.get('requestId')))
