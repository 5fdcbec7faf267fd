format: mllm-search.scenario/1
id: office-none-01
title: A client arrives to meet the CEO while her call runs over
environment: office
schedule_type: none
start_time: "10:05"
time_limit_min: 45
robot_start: {region: back_lobby}
query: >-
  A client, Robert Tanaka, has arrived for his 10:00 meeting with the CEO. Find him, a man in a
  black suit with a red tie and a briefcase, and give him the NDA to read before the meeting.
target:
  name: Robert Tanaka
  appearance: {role: client, clothing: black suit, accessories: [red tie, briefcase]}
  itinerary:
    - {region: reception_area, from: "09:52", to: "10:17", activity: waiting for the CEO, near: sofa}
    - {region: executive_office, from: "10:21", to: "11:00", activity: meeting with the CEO, near: chair}
database:
  - "Visitor log 09:52: Robert Tanaka (Tanaka Logistics) signed in at the front reception desk; host Margaret Okafor (CEO); meeting 10:00-11:00."
  - "CEO calendar: 09:00-10:15 call with the board chair in the Executive Office; 10:00-11:00 meeting with Robert Tanaka."
  - "Reception policy: visitors wait on the sofas in the Reception Area until their host collects them."
  - "Conference Room booked 10:00-11:00 by Lucas Moreau: vendor demo."
  - "Back Lobby: the back entrance is for staff and deliveries only."
distractors:
  - name: Margaret Okafor
    appearance: {role: executive, clothing: navy suit, accessories: [pearl necklace]}
    itinerary:
      - {region: executive_office, from: "09:00", to: "10:13", activity: call with the board chair, near: desk}
      - {region: reception_area, from: "10:16", to: "10:18", activity: collecting her guest, near: sofa}
      - {region: executive_office, from: "10:21", to: "11:00", activity: meeting, near: desk}
  - name: Paul Young
    appearance: {role: consultant, clothing: black suit, accessories: [blue tie, briefcase]}
    itinerary:
      - {region: conference_room, from: "09:55", to: "11:00", activity: vendor demo, near: chair}
  - name: Kurt Baum
    appearance: {role: client, clothing: black suit, accessories: [briefcase]}
    itinerary:
      - {region: reception_area, from: "10:00", to: "10:30", activity: waiting for his sales meeting, near: chair}
      - {region: meeting_rooms_north, from: "10:35", to: "11:30", activity: sales meeting, near: chair}
  - name: Grace Kim
    appearance: {role: receptionist, clothing: burgundy cardigan, accessories: [headset]}
    itinerary:
      - {region: reception_area, from: "08:00", to: "12:00", activity: front desk, near: reception desk}
rationale: >-
  Visitors have no schedule. He signed in at the front desk at 09:52, visitors wait in the
  Reception Area until collected, and the CEO's call runs until 10:15, so he is most likely on
  the Reception Area sofas; the other candidates are the Executive Office (where he goes at about
  10:20) and the Conference Room (booked by someone else). Paul Young in the Conference Room wears
  a black suit with a briefcase but a blue tie; Kurt Baum, another client waiting in the
  Reception Area, has the black suit and briefcase but no red tie.
