"""A self-signed TLS certificate for ``annotator serve --https`` (WebXR needs a secure context).

Made with the ``cryptography`` library: an ECDSA P-256 key and an X.509 certificate whose
subject alternative names list the host names and IP addresses the headset will use. The key
file is written with mode 0600, as a new file renamed into place (a symlink there is replaced,
never followed). An existing pair is reused while it is valid, covers the hosts asked for and its
key is the certificate's, so the headset's browser only has to accept it once; a damaged,
mismatched or symlinked pair is regenerated (it is the one ``--https`` made), and
``annotator serve --https --regenerate-cert`` makes a new one on demand.
"""

from __future__ import annotations

import datetime as _dt
import ipaddress
import os
import ssl
from pathlib import Path

from annotator.app.web.hosts import LOCALHOST, LOOPBACK_V4, LOOPBACK_V6
from annotator.errors import AnnotatorError

__all__ = ["CERT_NAME", "KEY_NAME", "default_cert_dir", "self_signed_certificate", "server_ssl_context"]

CERT_NAME = "annotator-cert.pem"
KEY_NAME = "annotator-key.pem"
DEFAULT_HOSTS = (LOCALHOST, LOOPBACK_V4, LOOPBACK_V6)  # the first is the certificate's common name


def default_cert_dir() -> Path:
    """Where ``--https`` keeps its certificate: $XDG_CONFIG_HOME/annotator/tls (~/.config/...)."""
    base = os.environ.get("XDG_CONFIG_HOME") or str(Path.home() / ".config")
    return Path(base) / "annotator" / "tls"


def _crypto():
    try:
        from cryptography import x509
        from cryptography.hazmat.primitives import hashes, serialization
        from cryptography.hazmat.primitives.asymmetric import ec
        from cryptography.x509.oid import NameOID
    except ImportError as exc:  # pragma: no cover - cryptography is a dependency
        raise AnnotatorError(
            "--https needs the 'cryptography' package: pip install cryptography"
        ) from exc
    return x509, hashes, serialization, ec, NameOID


def _san_entries(hosts: tuple[str, ...]):
    x509 = _crypto()[0]
    out = []
    for h in hosts:
        try:
            out.append(x509.IPAddress(ipaddress.ip_address(h)))
        except ValueError:
            out.append(x509.DNSName(h))
    return out


def _reusable(cert_path: Path, key_path: Path, hosts: tuple[str, ...]) -> bool:
    """Whether the pair on disk is ours and good: regular files (not symlinks), a certificate
    that parses, is valid for another day and covers ``hosts``, and a key that loads and is
    the certificate's. Anything else is regenerated (the pair in this directory is ours)."""
    if any(p.is_symlink() or not p.is_file() for p in (cert_path, key_path)):
        return False
    x509, _, serialization, _, _ = _crypto()
    try:
        cert = x509.load_pem_x509_certificate(cert_path.read_bytes())
        san = cert.extensions.get_extension_for_class(x509.SubjectAlternativeName).value
        key = serialization.load_pem_private_key(key_path.read_bytes(), password=None)
        raw = serialization.Encoding.DER, serialization.PublicFormat.SubjectPublicKeyInfo
        if key.public_key().public_bytes(*raw) != cert.public_key().public_bytes(*raw):
            return False  # a key that is not the certificate's
    except (ValueError, TypeError, OSError, x509.ExtensionNotFound):
        return False
    now = _dt.datetime.now(_dt.timezone.utc)
    if not (cert.not_valid_before_utc <= now < cert.not_valid_after_utc - _dt.timedelta(days=1)):
        return False
    have = set(san)
    return all(e in have for e in _san_entries(hosts))


def self_signed_certificate(
    directory: Path | str | None = None,
    hosts: tuple[str, ...] | list[str] = (),
    *,
    days: int = 825,
    force: bool = False,
) -> tuple[Path, Path]:
    """(certificate path, key path), PEM, in ``directory`` (default :func:`default_cert_dir`).

    The certificate is valid for localhost, 127.0.0.1 and ::1 and the extra ``hosts`` (DNS names
    or IP addresses, e.g. the machine's LAN address for a headset on Wi-Fi): its subject
    alternative names. A valid existing pair covering them is reused unless ``force``.
    ``days``: validity (825 is the most browsers accept).
    """
    hosts = tuple(dict.fromkeys([*DEFAULT_HOSTS, *(str(h).strip("[]") for h in hosts if str(h))]))
    d = Path(directory) if directory is not None else default_cert_dir()
    cert_path, key_path = d / CERT_NAME, d / KEY_NAME
    if not force and _reusable(cert_path, key_path, hosts):
        return cert_path, key_path
    x509, hashes, serialization, ec, NameOID = _crypto()
    key = ec.generate_private_key(ec.SECP256R1())
    name = x509.Name([
        x509.NameAttribute(NameOID.COMMON_NAME, hosts[0]),
        x509.NameAttribute(NameOID.ORGANIZATION_NAME, "annotator (self-signed)"),
    ])
    now = _dt.datetime.now(_dt.timezone.utc)
    cert = (
        x509.CertificateBuilder()
        .subject_name(name)
        .issuer_name(name)
        .public_key(key.public_key())
        .serial_number(x509.random_serial_number())
        .not_valid_before(now - _dt.timedelta(minutes=5))
        .not_valid_after(now + _dt.timedelta(days=days))
        .add_extension(x509.SubjectAlternativeName(_san_entries(hosts)), critical=False)
        .add_extension(x509.BasicConstraints(ca=False, path_length=None), critical=True)
        .add_extension(x509.ExtendedKeyUsage([x509.oid.ExtendedKeyUsageOID.SERVER_AUTH]), critical=False)
        .sign(key, hashes.SHA256())
    )
    try:
        d.mkdir(mode=0o700, parents=True, exist_ok=True)
        key_bytes = key.private_bytes(
            serialization.Encoding.PEM, serialization.PrivateFormat.PKCS8, serialization.NoEncryption()
        )
        _replace(key_path, key_bytes, 0o600)  # never through a symlink: a new file renamed over the name
        _replace(cert_path, cert.public_bytes(serialization.Encoding.PEM), 0o644)
    except OSError as exc:
        raise AnnotatorError(f"{d}: cannot write the TLS certificate ({exc.strerror})") from exc
    return cert_path, key_path


def _replace(path: Path, data: bytes, mode: int) -> None:
    """Write ``data`` to a new file beside ``path`` (O_EXCL | O_NOFOLLOW, ``mode``) and rename it
    over ``path``: a symlink at ``path`` is replaced, never followed."""
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    try:
        tmp.unlink()
    except FileNotFoundError:
        pass
    fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_NOFOLLOW", 0), mode)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.chmod(tmp, mode)
        os.replace(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def server_ssl_context(cert_path: Path | str, key_path: Path | str) -> ssl.SSLContext:
    """A TLS server context from a PEM certificate and key (a clear error if they don't load)."""
    ctx = ssl.SSLContext(ssl.PROTOCOL_TLS_SERVER)
    ctx.minimum_version = ssl.TLSVersion.TLSv1_2
    try:
        ctx.load_cert_chain(str(cert_path), str(key_path))
    except (OSError, ssl.SSLError) as exc:
        raise AnnotatorError(f"{cert_path} / {key_path}: cannot load the TLS certificate and key ({exc})") from exc
    return ctx
