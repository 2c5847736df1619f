"""What an editor completes in an annotation, asked of yaml-language-server over the
Language Server Protocol (stdio), as VS Code, Neovim and Emacs ask it.

In a list of states, block style (`- ch|`) and flow style (`states: [whole, ch|]`, as the
shipped files and the README write them) must both offer the vocabulary's state words,
most used first, each inserted as the word alone, and the relation keys (contains, in,
on, ...) only after every word. A bare "contains" or "in" is never offered as a word:
they need the map form.

Usage: completion_over_lsp.py SCHEMAS-DIR SERVER-FOLDER
  SERVER-FOLDER: where `npm ci` puts the pinned server (tests/editor/package-lock.json);
  done once, then reused. Exits 77 (skipped) when neither the server nor npm's registry
  can be had.
"""
import json
import os
import select
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SKIPPED = 77

DOCUMENTS = {
    "flow": "units:\n  - motion: chop\n    inputs:\n      - {object: onion, states: [whole, ch|]}\n",
    "block": "units:\n  - motion: chop\n    inputs:\n      - object: onion\n        states:\n          - whole\n"
             "          - ch|\n",
}


def server_in(folder):
    """The server's script, installed from the committed lock when it is not there yet."""
    script = os.path.join(folder, "node_modules", "yaml-language-server", "bin", "yaml-language-server")
    if not shutil.which("node"):
        print("skipped: no node to run yaml-language-server")
        return None
    if os.path.exists(script):
        return script
    if not shutil.which("npm"):
        print("skipped: no npm to install yaml-language-server")
        return None
    os.makedirs(folder, exist_ok=True)
    for name in ("package.json", "package-lock.json"):
        shutil.copy(os.path.join(HERE, name), folder)
    installed = subprocess.run(["npm", "ci", "--no-audit", "--no-fund", "--prefix", folder], capture_output=True,
                               text=True, timeout=600)
    if installed.returncode != 0 or not os.path.exists(script):
        print("skipped: npm could not install yaml-language-server:\n" + installed.stderr[-2000:])
        return None
    return script


class Server:
    """A language server on stdio: requests answered in order, the server's own requests
    (workspace/configuration) answered with completion and validation on."""

    def __init__(self, script):
        # Unbuffered: select() below sees what is in the pipe, not in a buffer of Python's.
        self.process = subprocess.Popen(["node", script, "--stdio"], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                        stderr=subprocess.DEVNULL, bufsize=0)
        self.last_id = 0

    def _write(self, message):
        body = json.dumps(message).encode()
        self.process.stdin.write(b"Content-Length: %d\r\n\r\n" % len(body) + body)
        self.process.stdin.flush()

    def _read_exactly(self, size):
        data = b""
        while len(data) < size:
            # A server that says nothing for a minute fails the test rather than hanging it.
            if not select.select([self.process.stdout], [], [], 60)[0]:
                raise RuntimeError("the language server said nothing for 60 s")
            chunk = self.process.stdout.read(size - len(data))
            if not chunk:
                raise RuntimeError("the language server stopped")
            data += chunk
        return data

    def _read(self):
        header = b""
        while not header.endswith(b"\r\n\r\n"):
            header += self._read_exactly(1)
        length = next(int(line.split(b":")[1]) for line in header.split(b"\r\n")
                      if line.lower().startswith(b"content-length"))
        return json.loads(self._read_exactly(length))

    def notify(self, method, params):
        self._write({"jsonrpc": "2.0", "method": method, "params": params})

    def request(self, method, params):
        self.last_id += 1
        self._write({"jsonrpc": "2.0", "id": self.last_id, "method": method, "params": params})
        while True:
            message = self._read()
            if "method" in message and "id" in message:
                settings = {"validate": True, "completion": True, "hover": True}
                items = message.get("params", {}).get("items", [])
                result = [settings for _ in items] if message["method"] == "workspace/configuration" else None
                self._write({"jsonrpc": "2.0", "id": message["id"], "result": result})
            elif message.get("id") == self.last_id:
                return message.get("result")

    def close(self):
        self.process.kill()
        self.process.wait()


def completions(server, path, text):
    """The completions offered at the text's '|', in the server's order: (label, insert)."""
    line = next(i for i, row in enumerate(text.split("\n")) if "|" in row)
    column = text.split("\n")[line].index("|")
    text = text.replace("|", "", 1)
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)
    uri = "file://" + path
    server.notify("textDocument/didOpen", {"textDocument": {"uri": uri, "languageId": "yaml", "version": 1,
                                                            "text": text}})
    result = server.request("textDocument/completion", {"textDocument": {"uri": uri},
                                                         "position": {"line": line, "character": column}})
    items = result["items"] if isinstance(result, dict) else result or []
    return [(item["label"], item.get("insertText", item.get("textEdit", {}).get("newText", item["label"])))
            for item in items]


def main(schemas, server_folder):
    script = server_in(server_folder)
    if not script:
        return SKIPPED
    with open(os.path.join(schemas, "vocabulary.schema.json"), encoding="utf-8") as f:
        vocabulary = json.load(f)["definitions"]
    words = [snippet["label"] for snippet in vocabulary["state_words"]["defaultSnippets"]]
    with open(os.path.join(schemas, "annotation.schema.json"), encoding="utf-8") as f:
        annotation = json.load(f)["definitions"]
    keys = next(alternative for alternative in annotation["state"]["oneOf"] if alternative.get("type") == "object")
    keys = list(keys["properties"])
    failures = []
    if not words or "contains" in words or "in" in words:
        failures.append(f"the vocabulary's state words are {words[:5]}...: none, or a key among them")
    work = tempfile.mkdtemp()
    server = Server(script)
    try:
        server.request("initialize", {"processId": os.getpid(), "rootUri": "file://" + work,
                                      "capabilities": {"workspace": {"configuration": True}}})
        server.notify("initialized", {})
        modeline = "# yaml-language-server: $schema=" + os.path.join(os.path.abspath(schemas),
                                                                     "annotation.schema.json") + "\n"
        for style, document in DOCUMENTS.items():
            offered = completions(server, os.path.join(work, style + ".yaml"),
                                  modeline + "video: {id: onion}\n" + document)
            labels = [label for label, _ in offered]
            offered_words = [label for label in labels if label in words]
            offered_keys = [label for label in labels if label in keys]
            if offered_words != words:
                failures.append(f"{style}: the state words offered are {offered_words[:6]}..., "
                                f"not the vocabulary's {words[:6]}... in its order")
            if sorted(offered_keys) != sorted(keys):
                failures.append(f"{style}: the relation keys offered are {offered_keys}, not {keys}")
            if offered_words and offered_keys and labels.index(offered_keys[0]) < labels.index(offered_words[-1]):
                failures.append(f"{style}: a relation key ({offered_keys[0]}) comes before a word: {labels}")
            inserted = dict(offered).get(words[0] if words else "", "")
            if words and inserted != words[0]:
                failures.append(f"{style}: '{words[0]}' inserts {inserted!r}, not the word alone")
            print(f"{style}: {len(offered_words)} words, then {len(offered_keys)} keys: {', '.join(labels[:4])}, ...")
    finally:
        server.close()
        shutil.rmtree(work)
    for failure in failures:
        print("FAIL", failure)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
