#!/usr/bin/env python3
"""Checks every internal link of a built MkDocs site: the page or file it names exists,
and so does the anchor (an element with that id) when it names one. MkDocs 1.4's strict
mode checks links to pages but not their anchors; this closes that gap.

Usage: check_site_links.py SITE_DIR   (exit 1, one line per broken link, when any is)
"""
import html.parser
import pathlib
import sys
import urllib.parse


class Page(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.ids, self.links = set(), []

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if attrs.get("id"):
            self.ids.add(attrs["id"])
        if tag == "a" and attrs.get("name"):
            self.ids.add(attrs["name"])
        target = attrs.get("href") if tag in ("a", "link") else attrs.get("src") if tag in ("img", "script") else None
        if target:
            self.links.append(target)


def parse(path):
    page = Page()
    page.feed(path.read_text(encoding="utf-8"))
    return page


def main():
    site = pathlib.Path(sys.argv[1]).resolve()
    pages = {path: parse(path) for path in site.rglob("*.html") if path.name != "404.html"}
    broken = []
    for path, page in sorted(pages.items()):
        for link in page.links:
            parts = urllib.parse.urlsplit(link)
            if parts.scheme or parts.netloc or link.startswith(("mailto:", "javascript:")):
                continue  # outside the site: not ours to check offline
            target = path if not parts.path else (path.parent / urllib.parse.unquote(parts.path)).resolve()
            if target.is_dir():
                target = target / "index.html"
            where = f"{path.relative_to(site)}: {link}"
            if site not in target.parents and target != site:
                broken.append(f"{where}: leaves the site")
            elif not target.exists():
                broken.append(f"{where}: no such file")
            elif parts.fragment and target.suffix == ".html":
                ids = pages[target].ids if target in pages else parse(target).ids
                if urllib.parse.unquote(parts.fragment) not in ids:
                    broken.append(f"{where}: no anchor #{parts.fragment}")
    for line in broken:
        print(f"check_site_links: {line}", file=sys.stderr)
    print(f"check_site_links: {len(pages)} pages, {sum(len(p.links) for p in pages.values())} links, "
          f"{len(broken)} broken")
    return 1 if broken else 0


if __name__ == "__main__":
    sys.exit(main())
