# master: see issue 4
