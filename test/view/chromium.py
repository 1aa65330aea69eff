"""A headless Chromium driven over the DevTools protocol through a pipe (standard library only).

    with Chromium() as browser:          # raises Unavailable when Chromium cannot start
        page = browser.open("file:///...")
        page.evaluate("1 + 1")
        png = page.screenshot()
        page.problems                     # console errors and warnings, exceptions, error logs
        page.requests                     # every URL the page asked for
"""

import base64
import json
import os
import select
import shutil
import subprocess
import tempfile
import time


class Unavailable(Exception):
    """Chromium is not installed or does not start here."""


class Failure(Exception):
    """Chromium started but a command failed or timed out."""


def find_chromium():
    for name in (os.environ.get("HOLES3D_CHROMIUM"), "chromium", "chromium-browser"):
        if name and shutil.which(name):
            return shutil.which(name)
    return None


class Page:
    def __init__(self, browser, session):
        self._browser = browser
        self._session = session
        self.problems = []
        self.requests = []

    def call(self, method, params=None, timeout=30):
        return self._browser.call(method, params, self._session, timeout)

    def _event(self, message):
        method, params = message.get("method"), message.get("params", {})
        if method == "Runtime.consoleAPICalled" and params.get("type") in ("error", "assert",
                                                                           "warning"):
            text = " ".join(str(arg.get("value", arg.get("description", "")))
                            for arg in params.get("args", []))
            self.problems.append("console.%s: %s" % (params["type"], text))
        elif method == "Runtime.exceptionThrown":
            details = params.get("exceptionDetails", {})
            exception = details.get("exception", {})
            self.problems.append("exception: %s %s" % (details.get("text", ""),
                                                       exception.get("description", "")))
        elif method == "Log.entryAdded" and params.get("entry", {}).get("level") == "error":
            self.problems.append("log error: %s" % params["entry"].get("text"))
        elif method == "Network.requestWillBeSent":
            self.requests.append(params.get("request", {}).get("url", ""))

    def evaluate(self, expression, timeout=30):
        """The value of a JavaScript expression (JSON-serialisable); raises on an exception."""
        result = self.call("Runtime.evaluate", {"expression": expression, "returnByValue": True,
                                                "awaitPromise": True}, timeout)
        if "exceptionDetails" in result:
            raise Failure("%s: %s" % (expression, result["exceptionDetails"]))
        return result["result"].get("value")

    def wait_for(self, expression, timeout=30):
        """Polls until the expression is truthy; returns its value."""
        deadline = time.monotonic() + timeout
        while True:
            value = self.evaluate(expression)
            if value:
                return value
            if time.monotonic() > deadline:
                raise Failure("timed out after %g s waiting for %s" % (timeout, expression))
            time.sleep(0.05)

    def click(self, x, y):
        """A left click at viewport coordinates, as a mouse makes it."""
        for event in ("mouseMoved", "mousePressed", "mouseReleased"):
            self.call("Input.dispatchMouseEvent", {"type": event, "x": x, "y": y,
                                                   "button": "left" if event != "mouseMoved"
                                                   else "none", "clickCount": 1})

    def drag(self, start, end, steps=10):
        """A left-button drag from `start` to `end` (viewport coordinates)."""
        mouse = lambda kind, x, y, buttons, **more: self.call(
            "Input.dispatchMouseEvent", dict(type=kind, x=x, y=y, buttons=buttons, **more))
        mouse("mouseMoved", start[0], start[1], 0)
        mouse("mousePressed", start[0], start[1], 1, button="left", clickCount=1)
        for i in range(1, steps + 1):
            mouse("mouseMoved", start[0] + (end[0] - start[0]) * i / steps,
                  start[1] + (end[1] - start[1]) * i / steps, 1, button="left")
        mouse("mouseReleased", end[0], end[1], 0, button="left", clickCount=1)

    def screenshot(self):
        """The viewport as PNG bytes."""
        result = self.call("Page.captureScreenshot", {"format": "png"}, timeout=60)
        return base64.b64decode(result["data"])


class Chromium:
    def __init__(self, width=1280, height=800):
        self.width, self.height = width, height
        self._pages = {}
        self._next_id = 0
        self._buffer = b""

    def __enter__(self):
        executable = find_chromium()
        if executable is None:
            raise Unavailable("no chromium executable on PATH (apt-get install chromium)")
        self._profile = tempfile.mkdtemp(prefix="holes3d-chromium-")
        self._log = open(os.path.join(self._profile, "stderr.txt"), "w+")
        to_chromium_read, to_chromium_write = os.pipe()
        from_chromium_read, from_chromium_write = os.pipe()

        # --remote-debugging-pipe: Chromium reads commands on fd 3 and writes on fd 4.
        def pipes_on_3_and_4():
            reading, writing = os.dup(to_chromium_read), os.dup(from_chromium_write)
            os.dup2(reading, 3)
            os.dup2(writing, 4)

        flags = [
            "--headless", "--no-sandbox", "--disable-gpu", "--enable-unsafe-swiftshader",
            "--disable-quic", "--no-first-run", "--disable-background-networking",
            "--disable-component-update", "--disable-sync", "--disable-extensions",
            "--hide-scrollbars", "--force-device-scale-factor=1", "--disable-dev-shm-usage",
            "--user-data-dir=" + self._profile, "--remote-debugging-pipe",
            "--window-size=%d,%d" % (self.width, self.height), "about:blank"]
        try:
            self._process = subprocess.Popen([executable] + flags, stdin=subprocess.DEVNULL,
                                             stdout=subprocess.DEVNULL, stderr=self._log,
                                             preexec_fn=pipes_on_3_and_4, close_fds=False)
        except OSError as error:
            self._cleanup()
            raise Unavailable("%s does not start: %s" % (executable, error))
        finally:
            os.close(to_chromium_read)
            os.close(from_chromium_write)
        self._write = to_chromium_write
        self._read = from_chromium_read
        try:
            self.version = self.call("Browser.getVersion", timeout=60)["product"]
        except Failure as error:
            self.__exit__(None, None, None)
            raise Unavailable("%s does not answer: %s" % (executable, error))
        return self

    def __exit__(self, *exception):
        if getattr(self, "_process", None) and self._process.poll() is None:
            try:
                self.call("Browser.close", timeout=10)
            except (Failure, OSError):
                pass
            try:
                self._process.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self._process.kill()
                self._process.wait()
        for fd in (getattr(self, "_write", None), getattr(self, "_read", None)):
            if fd is not None:
                try:
                    os.close(fd)
                except OSError:
                    pass
        self._write = self._read = None
        self._cleanup()
        return False

    def _cleanup(self):
        if getattr(self, "_log", None):
            self._log.close()
        shutil.rmtree(self._profile, ignore_errors=True)

    def stderr_tail(self, lines=15):
        try:
            with open(os.path.join(self._profile, "stderr.txt")) as log:
                return "".join(log.readlines()[-lines:])
        except OSError:
            return ""

    def _receive(self, deadline):
        while b"\0" not in self._buffer:
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                raise Failure("no answer from Chromium in time")
            ready, _, _ = select.select([self._read], [], [], remaining)
            if not ready:
                continue
            chunk = os.read(self._read, 1 << 20)
            if not chunk:
                raise Failure("Chromium closed the pipe (exit code %s): %s"
                              % (self._process.poll(), self.stderr_tail()))
            self._buffer += chunk
        message, self._buffer = self._buffer.split(b"\0", 1)
        return json.loads(message)

    def call(self, method, params=None, session=None, timeout=30):
        self._next_id += 1
        command = {"id": self._next_id, "method": method, "params": params or {}}
        if session:
            command["sessionId"] = session
        try:
            os.write(self._write, json.dumps(command).encode() + b"\0")
        except OSError as error:
            raise Failure("cannot send %s to Chromium: %s" % (method, error))
        deadline = time.monotonic() + timeout
        while True:
            message = self._receive(deadline)
            if message.get("id") == self._next_id:
                if "error" in message:
                    raise Failure("%s: %s" % (method, message["error"]))
                return message.get("result", {})
            page = self._pages.get(message.get("sessionId"))
            if page is not None:
                page._event(message)

    def open(self, url, timeout=60):
        """A new tab showing `url`, loaded, with its console, log and network recorded."""
        target = self.call("Target.createTarget", {"url": "about:blank"})["targetId"]
        session = self.call("Target.attachToTarget",
                            {"targetId": target, "flatten": True})["sessionId"]
        page = Page(self, session)
        self._pages[session] = page
        for domain in ("Runtime", "Log", "Network", "Page"):
            page.call(domain + ".enable")
        page.call("Emulation.setDeviceMetricsOverride", {"width": self.width,
                                                         "height": self.height,
                                                         "deviceScaleFactor": 1, "mobile": False})
        page.call("Page.navigate", {"url": url}, timeout)
        page.wait_for("document.readyState === 'complete'", timeout)
        return page
