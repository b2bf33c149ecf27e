"""The console's admission policy on its own: token, cookie, Host and Origin, each refusal
counted by its reason."""

from __future__ import annotations

from fathom.services.console.access import Access, is_loopback


def _cookie_of(verdict) -> str:
    return verdict.set_cookie.split(";", 1)[0]


def test_the_token_is_exchanged_for_a_strict_httponly_cookie_that_opens_the_socket():
    a = Access(8765)
    own = {"Host": "127.0.0.1:8765"}
    v = a.check_page("/", f"token={a.token}", own)
    assert v.ok and "HttpOnly" in v.set_cookie and "SameSite=Strict" in v.set_cookie
    assert a.token not in v.set_cookie  # the cookie carries a value of its own, not the token
    cookie = _cookie_of(v)
    assert a.check_page("/console.js", "", {**own, "Cookie": cookie}).ok
    assert a.check_socket("", {**own, "Origin": "http://127.0.0.1:8765", "Cookie": cookie}).ok
    assert a.check_socket("", {"Host": "localhost:8765", "Origin": "http://localhost:8765", "Cookie": cookie}).ok
    assert not a.refused


def test_foreign_origin_no_token_wrong_token_and_foreign_host_are_refused_and_counted():
    a = Access(8765)
    cookie = _cookie_of(a.check_page("/", f"token={a.token}", {"Host": "127.0.0.1:8765"}))
    own = {"Host": "127.0.0.1:8765", "Origin": "http://127.0.0.1:8765"}
    assert not a.check_socket("", {**own, "Origin": "http://evil.example", "Cookie": cookie}).ok  # CSWSH
    assert not a.check_socket(f"token={a.token}", {**own, "Origin": "null"}).ok
    assert not a.check_socket(f"token={a.token}", {"Host": "127.0.0.1:8765"}).ok  # no Origin at all
    assert not a.check_socket("", own).ok
    assert not a.check_socket("token=" + "A" * 43, own).ok
    assert not a.check_page("/", "", {"Host": "127.0.0.1:8765"}).ok
    assert not a.check_page("/", "", {"Host": "evil.example:8765", "Cookie": cookie}).ok  # DNS rebinding
    assert not a.check_socket("", {**own, "Cookie": "fathom-console-8765=guessed"}).ok
    assert not a.check_socket("token=" + "x" * 5000, own).ok  # bounded before it is parsed
    assert not a.check_socket("", {**own, "Cookie": "a=" + "x" * 5000}).ok
    assert dict(a.refused) == {"origin": 3, "no_token": 4, "wrong_token": 2, "host": 1}


def test_another_start_makes_another_token_and_cookie():
    a, b = Access(8765), Access(8765)
    assert a.token != b.token
    cookie = _cookie_of(a.check_page("/", f"token={a.token}", {"Host": "127.0.0.1:8765"}))
    own = {"Host": "127.0.0.1:8765", "Origin": "http://127.0.0.1:8765"}
    assert not b.check_socket(f"token={a.token}", own).ok
    assert not b.check_socket("", {**own, "Cookie": cookie}).ok
    assert dict(b.refused) == {"wrong_token": 1, "no_token": 1}


def test_a_published_port_is_named_by_its_origin():
    a = Access(8765, "0.0.0.0", origins=("http://127.0.0.1:18080",))
    assert a.url.startswith("http://127.0.0.1:18080/?token=")
    assert a.check_socket(f"token={a.token}", {"Host": "127.0.0.1:18080", "Origin": "http://127.0.0.1:18080"}).ok
    assert not a.check_socket(f"token={a.token}", {"Host": "127.0.0.1:8765", "Origin": "http://127.0.0.1:8765"}).ok


def test_loopback():
    assert is_loopback("127.0.0.1") and is_loopback("localhost") and is_loopback("::1") and is_loopback("127.0.0.2")
    assert not is_loopback("0.0.0.0") and not is_loopback("192.168.1.4") and not is_loopback("example.org")
