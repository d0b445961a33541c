"""hydroride.__version__ is the command line's version: the same build, one number."""
import subprocess
import unittest

import hydroride
from common import BINARY


class Version(unittest.TestCase):
    def test_version_equals_the_command_line(self):
        printed = subprocess.run([BINARY, "--version"], check=True, capture_output=True, text=True).stdout
        # "hydroride <version> (<commit>)"
        self.assertEqual(printed.split()[1], hydroride.__version__)
        self.assertIn("(%s)" % hydroride.build_commit, printed)


if __name__ == "__main__":
    unittest.main()
