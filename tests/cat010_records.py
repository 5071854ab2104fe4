"""The CAT010 records of a pcap as tshark decodes them, one dict per record: the independent
decoder's view of our plots and tracks (field names as tshark's JSON gives them, e.g.
asterix.010_041_LAT). One UDP frame may carry several records, so they are read from the JSON
tree, not from `-T fields`."""
import json
import subprocess


def _first_fields(node, found):
    """Every asterix.010_* field under node, the first occurrence of each (a record has one)."""
    if isinstance(node, dict):
        for key, value in node.items():
            if key.startswith("asterix.010_"):
                found.setdefault(key, value[0] if isinstance(value, list) else value)
            _first_fields(value, found)
    elif isinstance(node, list):
        for value in node:
            _first_fields(value, found)


def cat010_records(pcap_path, udp_port):
    """The records of every frame sent to udp_port in pcap_path, in the order they were sent."""
    decoded = subprocess.run(["tshark", "-r", pcap_path, "-d", f"udp.port=={udp_port},asterix", "-T", "json",
                              "--no-duplicate-keys"], capture_output=True, text=True, check=True).stdout
    records = []
    for packet in json.loads(decoded):
        asterix = packet["_source"]["layers"].get("asterix")
        for block in asterix if isinstance(asterix, list) else [asterix]:
            for key, messages in block.items():
                if not key.startswith("asterix.message"):
                    continue
                for message in messages if isinstance(messages, list) else [messages]:
                    record = {}
                    _first_fields(message, record)
                    records.append(record)
    return records
