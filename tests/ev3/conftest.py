# conftest.py -- the end-to-end EV3 tests: the `book` mark (tests that need the book's programs).


def pytest_configure(config):
    config.addinivalue_line('markers', 'book: needs the book\'s Projects/LEGO programs (ERGO_LEGO_BOOK)')
